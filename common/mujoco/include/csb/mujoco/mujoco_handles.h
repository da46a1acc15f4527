// Owning handles for MuJoCo's C structs: a model and its data are freed by their unique_ptr, never by hand, and a
// file is loaded with one wording for its errors.
#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace csb {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// A model with one data of it; the data is declared last, so it is freed first.
struct MjModelAndData {
  MjModelPtr model;
  MjDataPtr data;
  explicit operator bool() const { return model && data; }
};

// Loads an MJCF (or URDF) file. On failure returns null and sets *error to "cannot load '<path>': <MuJoCo's
// reason>".
MjModelPtr LoadMjModel(const std::string& path, std::string* error);

// A fresh data of m, null when MuJoCo cannot allocate it.
MjDataPtr MakeMjData(const mjModel* m);

// LoadMjModel and MakeMjData together; on failure both are null and *error says why.
MjModelAndData LoadMjModelAndData(const std::string& path, std::string* error);

}  // namespace csb
