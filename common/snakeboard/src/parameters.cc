#include "csb/snakeboard/parameters.h"

#include <cmath>

namespace csb::snakeboard {
namespace {

std::string RequirePositive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    return std::string("parameter ") + name + " must be finite and > 0, got " + std::to_string(value);
  }
  return {};
}

}  // namespace

std::string ValidateParameters(const Parameters& params) {
  const std::pair<const char*, double> positive[] = {
      {"m", params.m}, {"l", params.l}, {"J", params.J}, {"Jr", params.Jr}, {"Jw", params.Jw}};
  for (const auto& [name, value] : positive) {
    if (std::string error = RequirePositive(name, value); !error.empty()) return error;
  }
  if (!std::isfinite(params.g) || params.g < 0.0) {
    return "parameter g must be finite and >= 0, got " + std::to_string(params.g);
  }
  if (!std::isfinite(params.incline) || std::abs(params.incline) >= M_PI / 2) {
    return "incline must be finite with |incline| < pi/2, got " + std::to_string(params.incline);
  }
  if (!std::isfinite(params.rolling_resistance) || params.rolling_resistance < 0.0 ||
      params.rolling_resistance > 0.1) {
    return "parameter rolling_resistance must be in [0, 0.1], got " + std::to_string(params.rolling_resistance);
  }
  if (!std::isfinite(params.rolling_damping) || params.rolling_damping < 0.0) {
    return "parameter rolling_damping must be finite and >= 0, got " + std::to_string(params.rolling_damping);
  }
  return {};
}

}  // namespace csb::snakeboard
