// The simplified model's parameters as a YAML "snakeboard:" section, the form tools/identify writes and a process
// reads to use fitted values instead of the defaults:
//   snakeboard:
//     m: 6.0      # kg
//     l: 0.2      # m
//     J: 0.016    # kg m^2
//     Jr: 0.072
//     Jw: 0.0013
//     rolling_resistance: 0.005   # Crr (tools/identify --coast)
//     rolling_damping: 0.002      # 1/s
// Keys left out keep the caller's values; g and incline are accepted too. Other sections of the file are ignored.
#pragma once

#include <string>

#include "csb/snakeboard/parameters.h"

namespace csb::snakeboard {

// Overrides *params with the keys of the "snakeboard:" section of the YAML file at path. Returns the error,
// "FILE: KEY: REASON" (csb/config_error.h: missing file, no section, unknown key, non-number, or values
// ValidateParameters() refuses), empty on success; *params is unchanged on error.
std::string LoadParametersYaml(const std::string& path, Parameters* params);

// The same, from YAML text.
std::string ParseParametersYaml(const std::string& text, Parameters* params);

// The "snakeboard:" section for these parameters (every key, full precision).
std::string ParametersYamlSection(const Parameters& params);

}  // namespace csb::snakeboard
