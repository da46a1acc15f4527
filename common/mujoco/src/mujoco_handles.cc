#include "csb/mujoco/mujoco_handles.h"

namespace csb {

MjModelPtr LoadMjModel(const std::string& path, std::string* error) {
  char reason[1024] = "";
  MjModelPtr model(mj_loadXML(path.c_str(), nullptr, reason, sizeof(reason)));
  if (!model) *error = "cannot load '" + path + "': " + (reason[0] ? reason : "unknown MuJoCo error");
  return model;
}

MjDataPtr MakeMjData(const mjModel* m) { return MjDataPtr(mj_makeData(m)); }

MjModelAndData LoadMjModelAndData(const std::string& path, std::string* error) {
  MjModelAndData out;
  out.model = LoadMjModel(path, error);
  if (!out.model) return out;
  out.data = MakeMjData(out.model.get());
  if (!out.data) {
    *error = "cannot allocate MuJoCo data for '" + path + "'";
    out.model.reset();
  }
  return out;
}

}  // namespace csb
