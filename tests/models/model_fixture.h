// Loading the project's MuJoCo models in tests: owning handles and name look-ups that fail the test loudly.
#pragma once

#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include <memory>
#include <string>
#include <string_view>

namespace csb::test {

using ModelPtr = MjModelPtr;
using DataPtr = MjDataPtr;

// Loads models/<file>; on failure returns null and puts MuJoCo's message in *error.
ModelPtr LoadModel(std::string_view file, std::string* error);

// Id of a named element, -1 if absent.
int Id(const mjModel* m, mjtObj type, std::string_view name);

// Number of MuJoCo warnings of any kind raised so far in d.
int WarningCount(const mjData* d);

}  // namespace csb::test
