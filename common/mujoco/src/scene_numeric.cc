#include "csb/mujoco/scene_numeric.h"

#include <cmath>

namespace csb {

int SceneNumericAddress(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0 || m->numeric_size[id] < 1) return -1;
  return m->numeric_adr[id];
}

double SceneNumeric(const mjModel* m, const char* name) {
  const int adr = SceneNumericAddress(m, name);
  return adr < 0 ? std::nan("") : m->numeric_data[adr];
}

bool SetSceneNumeric(mjModel* m, const char* name, double value) {
  const int adr = SceneNumericAddress(m, name);
  if (adr < 0) return false;
  m->numeric_data[adr] = value;
  return true;
}

}  // namespace csb
