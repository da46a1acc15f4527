#include "csb/cassie_board_sim/wheel_rolling_resistance.h"

#include <cmath>

#include <csb/mujoco/scene_numeric.h>

namespace csb {
namespace {

const char* const kWheelNames[WheelRollingResistance::kNumWheels] = {"wheel_back_left", "wheel_back_right",
                                                                     "wheel_front_left", "wheel_front_right"};
constexpr char kNumericName[] = "rolling_resistance";

}  // namespace

double SceneRollingResistance(const mjModel* m) { return SceneNumeric(m, kNumericName); }

bool SetSceneRollingResistance(double crr, mjModel* m, std::string* error) {
  if (SetSceneNumeric(m, kNumericName, crr)) return true;
  *error = "scene has no custom numeric 'rolling_resistance' (models/snakeboard.xml)";
  return false;
}

bool WheelRollingResistance::Bind(const mjModel* m, std::string* error) {
  bound_ = false;
  int found = 0;
  for (int w = 0; w < kNumWheels; ++w) found += mj_name2id(m, mjOBJ_GEOM, kWheelNames[w]) >= 0;
  if (found == 0) return true;  // no board in this scene
  for (int w = 0; w < kNumWheels; ++w) {
    const int g = mj_name2id(m, mjOBJ_GEOM, kWheelNames[w]);
    const int j = mj_name2id(m, mjOBJ_JOINT, kWheelNames[w]);
    if (g < 0 || m->geom_type[g] != mjGEOM_SPHERE || j < 0 || m->jnt_type[j] != mjJNT_HINGE ||
        m->geom_bodyid[g] != m->jnt_bodyid[j]) {
      *error = std::string("scene: wheel '") + kWheelNames[w] + "' needs a sphere geom and a hinge joint of that name";
      return false;
    }
    geom_[w] = g;
    dof_[w] = m->jnt_dofadr[j];
    radius_[w] = m->geom_size[3 * g];
  }
  numeric_adr_ = SceneNumericAddress(m, kNumericName);
  if (numeric_adr_ < 0) {
    *error = "scene: the board has wheels but no custom numeric 'rolling_resistance'";
    return false;
  }
  const double crr = m->numeric_data[numeric_adr_];
  if (!std::isfinite(crr) || crr < 0 || crr > 0.1) {
    *error = "scene: rolling_resistance must be in [0, 0.1]";
    return false;
  }
  bound_ = true;
  return true;
}

void WheelRollingResistance::Update(mjModel* m, const mjData* d) const {
  if (!bound_) return;
  std::array<double, kNumWheels> load{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (int w = 0; w < kNumWheels; ++w) {
      if (con.geom1 != geom_[w] && con.geom2 != geom_[w]) continue;
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      if (f[0] > 0) load[w] += f[0];
    }
  }
  const double crr = m->numeric_data[numeric_adr_];
  for (int w = 0; w < kNumWheels; ++w) m->dof_frictionloss[dof_[w]] = crr * load[w] * radius_[w];
}

std::array<double, WheelRollingResistance::kNumWheels> WheelRollingResistance::ResistingForces(
    const mjModel* m) const {
  std::array<double, kNumWheels> f{};
  if (!bound_) return f;
  for (int w = 0; w < kNumWheels; ++w) f[w] = m->dof_frictionloss[dof_[w]] / radius_[w];
  return f;
}

}  // namespace csb
