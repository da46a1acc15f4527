#include "sim_flags.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>

namespace csb::snakeboard {
namespace {

// Strict number parse: the whole field must be a finite number.
bool ParseFinite(const std::string& field, double* value) {
  const char* begin = field.c_str();
  char* end = nullptr;
  *value = std::strtod(begin, &end);
  while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
  return end != begin && end != nullptr && *end == '\0' && std::isfinite(*value);
}

}  // namespace

template <std::size_t N>
std::string ParseNumberList(const std::string& text, const char* what, std::array<double, N>* values) {
  std::size_t count = 0, begin = 0;
  while (begin <= text.size()) {  // every comma-separated field, empty ones included
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string field = text.substr(begin, comma - begin);
    if (count < N && !ParseFinite(field, &(*values)[count])) {
      return std::string(what) + ": '" + field + "' is not a finite number";
    }
    ++count;
    begin = comma + 1;
  }
  if (count != N) {
    return std::string(what) + ": expected " + std::to_string(N) + " comma-separated values, got " +
           std::to_string(count) + " in '" + text + "'";
  }
  return {};
}

template std::string ParseNumberList<3>(const std::string&, const char*, std::array<double, 3>*);
template std::string ParseNumberList<6>(const std::string&, const char*, std::array<double, 6>*);

std::string BuildSimulationConfig(const SimFlags& flags, SimulationConfig* config) {
  const std::optional<GaitPreset> preset = ParseGaitPreset(flags.gait);
  if (!preset) return "--gait: unknown gait '" + flags.gait + "' (drive, parking, rotate, drive_literature)";
  if (flags.input != "torque" && flags.input != "shape") {
    return "--input: expected 'torque' or 'shape', got '" + flags.input + "'";
  }
  config->mode = flags.input == "torque" ? InputMode::kTorque : InputMode::kShape;
  config->gait = PresetGait(*preset);
  struct Override {
    const std::string& text;
    const char* flag;
    double Sinusoid::*field;
  };
  for (const Override& o : {Override{flags.amplitude, "--a", &Sinusoid::amplitude},
                            Override{flags.frequency, "--w", &Sinusoid::frequency},
                            Override{flags.phase, "--phase", &Sinusoid::phase}}) {
    if (o.text.empty()) continue;
    std::array<double, 3> values{};
    if (std::string error = ParseNumberList(o.text, o.flag, &values); !error.empty()) return error;
    for (int i = 0; i < 3; ++i) config->gait.inputs[i].*o.field = values[i];
  }
  config->initial.setZero();
  if (!flags.initial.empty()) {
    std::array<double, 6> values{};
    if (std::string error = ParseNumberList(flags.initial, "--initial", &values); !error.empty()) return error;
    for (int i = 0; i < 6; ++i) config->initial[i] = values[i];
  }
  config->params = flags.params;
  config->duration = flags.duration;
  config->dt = flags.dt;
  config->output_period = flags.output_period;
  return ValidateConfig(*config);
}

std::string SummaryLine(const SimulationSummary& summary) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "t_end %.3f s  displacement (%.4f, %.4f) m  |d| %.4f m  rotation %.4f rad  "
                "worst residual %.3e m/s  worst drift %.3e m/s",
                summary.t_end, summary.displacement.x(), summary.displacement.y(), summary.displacement.norm(),
                summary.rotation, summary.worst_residual, summary.worst_drift);
  return line;
}

}  // namespace csb::snakeboard
