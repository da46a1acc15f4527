#include "csb/cassie_board_sim/foot_bindings.h"

#include <cmath>

#include <csb/mujoco/scene_numeric.h>

namespace csb {
namespace {

using Names = std::array<std::array<const char*, FootBindings::kPointsPerFoot>, FootBindings::kNumFeet>;
constexpr Names kConnectNames = {
    {{"binding_front_toe", "binding_front_heel"}, {"binding_back_toe", "binding_back_heel"}}};
constexpr Names kSiteNames = {{{"left_toe_point", "left_heel_point"}, {"right_toe_point", "right_heel_point"}}};
constexpr char kNumericName[] = "binding_strength";
constexpr double kMaxStrength = 1e4;  // N

}  // namespace

double SceneBindingStrength(const mjModel* m) { return SceneNumeric(m, kNumericName); }

bool SetSceneBindingStrength(double newtons, mjModel* m, std::string* error) {
  if (SetSceneNumeric(m, kNumericName, newtons)) return true;
  *error = "scene has no bindings (custom numeric 'binding_strength', models/bindings.xml)";
  return false;
}

bool FootBindings::Bind(const mjModel* m, std::string* error) {
  bound_ = false;
  int found = 0;
  for (int f = 0; f < kNumFeet; ++f)
    for (int p = 0; p < kPointsPerFoot; ++p) {
      eq_[f][p] = mj_name2id(m, mjOBJ_EQUALITY, kConnectNames[f][p]);
      site_[f][p] = mj_name2id(m, mjOBJ_SITE, kSiteNames[f][p]);
      found += eq_[f][p] >= 0;
    }
  numeric_adr_ = SceneNumericAddress(m, kNumericName);
  if (found == 0 && numeric_adr_ < 0) return true;  // a scene without bindings
  if (found != kNumFeet * kPointsPerFoot || numeric_adr_ < 0) {
    *error = "scene: bindings need the connects binding_{front,back}_{toe,heel} and the numeric 'binding_strength'";
    return false;
  }
  for (int f = 0; f < kNumFeet; ++f)
    for (int p = 0; p < kPointsPerFoot; ++p) {
      const int e = eq_[f][p], s = site_[f][p];
      if (m->eq_type[e] != mjEQ_CONNECT || s < 0 || m->site_bodyid[s] != m->eq_obj2id[e]) {
        *error = std::string("scene: '") + kConnectNames[f][p] + "' must connect its pad to the body of site '" +
                 kSiteNames[f][p] + "'";
        return false;
      }
    }
  const double strength = m->numeric_data[numeric_adr_];
  if (!std::isfinite(strength) || strength < 0 || strength > kMaxStrength) {
    *error = "scene: binding_strength must be in [0, 10000] N";
    return false;
  }
  bound_ = true;
  return true;
}

void FootBindings::Engage(mjModel* m, const mjData* d) {
  Release(m);
  releases_ = 0;
  peak_force_ = 0.0;
  over_steps_.fill(0);
  strength_ = 0.0;
  if (!bound_) return;
  strength_ = m->numeric_data[numeric_adr_];
  if (strength_ <= 0.0) return;
  for (int f = 0; f < kNumFeet; ++f) {
    for (int p = 0; p < kPointsPerFoot; ++p) {
      // A connect's data: the anchor in body1's frame (0..2), the same point in body2's frame (3..5). The point is
      // the foot's contact site, in the pad's frame where it stands now.
      const int e = eq_[f][p], s = site_[f][p], pad = m->eq_obj1id[e];
      mjtNum* data = m->eq_data + mjNEQDATA * e;
      mjtNum rel[3];
      mju_sub3(rel, d->site_xpos + 3 * s, d->xpos + 3 * pad);
      mju_mulMatTVec(data, d->xmat + 9 * pad, rel, 3, 3);
      mju_copy3(data + 3, m->site_pos + 3 * s);
      m->eq_active[e] = 1;
    }
    engaged_[f] = true;
  }
}

void FootBindings::Release(mjModel* m) {
  engaged_.fill(false);
  if (!bound_) return;
  for (const auto& foot : eq_)
    for (const int e : foot) m->eq_active[e] = 0;
}

void FootBindings::Update(mjModel* m, const mjData* d) {
  if (!bound_ || strength_ <= 0.0) return;
  // One pass over the solve's rows: a connect's three rows are consecutive, its point's position error in the world
  // frame, and their forces are the force the point carried (N).
  std::array<bool, kNumFeet> over{};
  for (int r = 0; r + 2 < d->nefc; ++r) {
    if (d->efc_type[r] != mjCNSTR_EQUALITY) continue;
    for (int f = 0; f < kNumFeet; ++f) {
      if (!engaged_[f] || (d->efc_id[r] != eq_[f][0] && d->efc_id[r] != eq_[f][1])) continue;
      const double force = std::sqrt(d->efc_force[r] * d->efc_force[r] + d->efc_force[r + 1] * d->efc_force[r + 1] +
                                     d->efc_force[r + 2] * d->efc_force[r + 2]);
      peak_force_ = std::fmax(peak_force_, force);
      over[f] = over[f] || force > 0.5 * strength_;
      r += 2;
      break;
    }
  }
  for (int f = 0; f < kNumFeet; ++f) {
    if (!engaged_[f]) continue;
    over_steps_[f] = over[f] ? over_steps_[f] + 1 : 0;
    if (over_steps_[f] < kBreakSteps) continue;
    for (const int e : eq_[f]) m->eq_active[e] = 0;
    engaged_[f] = false;
    ++releases_;
  }
}

}  // namespace csb
