// Scenario specs from YAML files (tools/scenario/specs/*.yaml are the built-in scenarios written out, to copy and
// edit). Every key is optional: a spec starts from the scenario named by `base` (or the defaults of ScenarioSpec)
// and each key present replaces one setting. A file that cannot be run as written (unknown key, wrong type,
// non-finite number, impossible value, an obstacle on the start pose) is refused with the file, the line, the
// key and the reason, before any process starts.
#pragma once

#include <stdexcept>
#include <string>

#include "scenario.h"

namespace csb::scenario {

class SpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SpecError.
ScenarioSpec LoadScenarioSpecFile(const std::string& path);
// The same from YAML text; `source` names it in the messages.
ScenarioSpec ParseScenarioSpec(const std::string& yaml_text, const std::string& source);

}  // namespace csb::scenario
