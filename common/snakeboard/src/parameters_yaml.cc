#include "csb/snakeboard/parameters_yaml.h"

#include <cstdio>
#include <utility>
#include <vector>

#include "csb/yaml_file.h"

namespace csb::snakeboard {
namespace {

std::vector<std::pair<const char*, double Parameters::*>> Fields() {
  return {{"m", &Parameters::m},   {"l", &Parameters::l},   {"J", &Parameters::J},
          {"Jr", &Parameters::Jr}, {"Jw", &Parameters::Jw}, {"g", &Parameters::g},
          {"incline", &Parameters::incline}, {"rolling_resistance", &Parameters::rolling_resistance},
          {"rolling_damping", &Parameters::rolling_damping}};
}

void ApplySection(const YamlFile& r, Parameters* params) {
  const YAML::Node section = r.Section("snakeboard");
  Parameters result = *params;
  for (const auto& entry : section) {
    const std::string key = "snakeboard." + entry.first.as<std::string>();
    bool known = false;
    for (const auto& [name, member] : Fields()) {
      if (key != std::string("snakeboard.") + name) continue;
      known = true;
      result.*member = r.Number(key);
    }
    if (!known) r.Fail(key, "unknown key (known: m, l, J, Jr, Jw, g, incline, rolling_resistance, rolling_damping)");
  }
  const std::string invalid = ValidateParameters(result);
  if (!invalid.empty()) r.Fail("snakeboard", invalid);
  *params = result;
}

// The error of applying the file `read` returns, empty on success.
template <class Read>
std::string Checked(Read read, Parameters* params) {
  try {
    ApplySection(read(), params);
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}

}  // namespace

std::string ParseParametersYaml(const std::string& text, Parameters* params) {
  return Checked([&] { return YamlFile::Parse(text, "snakeboard parameters"); }, params);
}

std::string LoadParametersYaml(const std::string& path, Parameters* params) {
  return Checked([&] { return YamlFile::Load(path); }, params);
}

std::string ParametersYamlSection(const Parameters& params) {
  std::string out = "snakeboard:\n";
  for (const auto& [name, member] : Fields()) {
    char line[96];
    std::snprintf(line, sizeof line, "  %s: %.17g\n", name, params.*member);
    out += line;
  }
  return out;
}

}  // namespace csb::snakeboard
