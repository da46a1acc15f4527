#include "csb/cassie_board_sim/foot_bindings.h"

#include <cmath>
#include <cstdio>

namespace csb {
namespace {

constexpr const char* kWeldNames[FootBindings::kNumBindings] = {"binding_front", "binding_back"};
constexpr char kNumericName[] = "binding_strength";
constexpr double kMaxStrength = 1e4;  // N
static_assert(mjNEQDATA == 11, "the weld data layout of MuJoCo 2.2.2: anchor, relative pose, torque scale");

int NumericAddress(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, kNumericName);
  if (id < 0 || m->numeric_size[id] < 1) return -1;
  return m->numeric_adr[id];
}

}  // namespace

double SceneBindingStrength(const mjModel* m) {
  const int adr = NumericAddress(m);
  return adr < 0 ? std::nan("") : m->numeric_data[adr];
}

bool SetSceneBindingStrength(double newtons, mjModel* m, std::string* error) {
  const int adr = NumericAddress(m);
  if (adr < 0) {
    *error = "scene has no bindings (custom numeric 'binding_strength', models/bindings.xml)";
    return false;
  }
  m->numeric_data[adr] = newtons;
  return true;
}

bool FootBindings::Bind(const mjModel* m, std::string* error) {
  bound_ = false;
  int found = 0;
  for (int i = 0; i < kNumBindings; ++i) {
    eq_[i] = mj_name2id(m, mjOBJ_EQUALITY, kWeldNames[i]);
    if (eq_[i] >= 0) ++found;
  }
  numeric_adr_ = NumericAddress(m);
  if (found == 0 && numeric_adr_ < 0) return true;  // a scene without bindings
  if (found != kNumBindings || numeric_adr_ < 0) {
    *error = "scene: bindings need the welds 'binding_front' and 'binding_back' and the numeric 'binding_strength'";
    return false;
  }
  for (int i = 0; i < kNumBindings; ++i) {
    if (m->eq_type[eq_[i]] != mjEQ_WELD) {
      *error = std::string("scene: equality '") + kWeldNames[i] + "' must be a weld";
      return false;
    }
  }
  const double s = m->numeric_data[numeric_adr_];
  if (!std::isfinite(s) || s < 0 || s > kMaxStrength) {
    *error = "scene: binding_strength must be in [0, 10000] N";
    return false;
  }
  bound_ = true;
  return true;
}

void FootBindings::Engage(mjModel* m, const mjData* d) {
  releases_ = 0;
  peak_force_ = peak_torque_ = 0.0;
  over_steps_.fill(0);
  engaged_.fill(false);
  strength_ = 0.0;
  if (!bound_) return;
  strength_ = m->numeric_data[numeric_adr_];
  for (int i = 0; i < kNumBindings; ++i) {
    const int e = eq_[i];
    m->eq_active[e] = 0;
    if (strength_ <= 0.0) continue;
    // MuJoCo 2.2.2's weld data: the anchor in body2's frame (0..2), body2's pose in body1's frame (position 3..5,
    // orientation 6..9), the torque scale (10). Anchored at the foot's origin, with the present pose, the binding
    // holds the foot where it stands.
    const int b1 = m->eq_obj1id[e], b2 = m->eq_obj2id[e];
    mjtNum* data = m->eq_data + mjNEQDATA * e;
    mju_zero3(data);
    mjtNum rel[3];
    mju_sub3(rel, d->xpos + 3 * b2, d->xpos + 3 * b1);
    mju_mulMatTVec(data + 3, d->xmat + 9 * b1, rel, 3, 3);
    mjtNum inv1[4];
    mju_negQuat(inv1, d->xquat + 4 * b1);
    mju_mulQuat(data + 6, inv1, d->xquat + 4 * b2);
    m->eq_active[e] = 1;
    engaged_[i] = true;
  }
}

void FootBindings::Release(mjModel* m) {
  engaged_.fill(false);
  if (bound_)
    for (const int e : eq_) m->eq_active[e] = 0;
}

void FootBindings::Update(mjModel* m, const mjData* d) {
  if (!bound_ || strength_ <= 0.0) return;
  for (int i = 0; i < kNumBindings; ++i) {
    if (!engaged_[i]) continue;
    int first = -1;
    for (int r = 0; r < d->nefc; ++r)
      if (d->efc_type[r] == mjCNSTR_EQUALITY && d->efc_id[r] == eq_[i]) {
        first = r;
        break;
      }
    if (first < 0 || first + 6 > d->nefc) continue;
    // A weld's six consecutive rows: the position error (force, N), then the orientation error, whose Jacobian is
    // half the angular one (torque = efc_force / 2, N m).
    double force2 = 0.0, torque2 = 0.0;
    const double torque_scale = m->eq_data[mjNEQDATA * eq_[i] + 10];  // 0: a point binding, no moment rows
    for (int k = 0; k < 3; ++k) {
      force2 += d->efc_force[first + k] * d->efc_force[first + k];
      const double t = 0.5 * torque_scale * d->efc_force[first + 3 + k];
      torque2 += t * t;
    }
    const double force = std::sqrt(force2), torque = std::sqrt(torque2);
    peak_force_ = std::fmax(peak_force_, force);
    peak_torque_ = std::fmax(peak_torque_, torque);
    const bool over = force > strength_ || torque > strength_ * kLeverArm;
    over_steps_[i] = over ? over_steps_[i] + 1 : 0;
    if (over_steps_[i] >= kBreakSteps) {
      m->eq_active[eq_[i]] = 0;
      engaged_[i] = false;
      ++releases_;
    }
  }
}

}  // namespace csb
