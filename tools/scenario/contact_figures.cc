#include "contact_figures.h"

#include <algorithm>
#include <cmath>

#include <csb/cassie_joints.h>

#include "json_value.h"

namespace csb::scenario {
namespace {

// The simulated foot-pad friction is the scenario's mu, so a contact cannot hold a ratio above it: a ratio at the
// cone (within 2 %) is a sliding contact. (MuJoCo's pyramidal cone lets the ratio reach a little above mu along
// the diagonals; that counts too.)
constexpr double kAtTheCone = 0.98;
constexpr double kLoaded = 5.0;  // N: below this a contact's ratio is noise
// The springs take the weight in the first second: normal forces are judged after it.
constexpr int64_t kSettledUs = 1000000;

void KeepMax(std::optional<double>* m, double v) {
  if (!*m || v > **m) *m = v;
}
void KeepMin(std::optional<double>* m, double v) {
  if (!*m || v < **m) *m = v;
}

}  // namespace

void ContactFiguresAccumulator::OnTruth(const ground_truth_t& t) {
  const double dt = last_utime_ >= 0 && t.utime > last_utime_ ? (t.utime - last_utime_) * 1e-6 : 0.0;
  last_utime_ = t.utime;
  f_.duration_s += dt;
  ++f_.truth_samples;
  bool at_cone = false;
  for (int i = 0; i < 4; ++i) {
    const double fn = t.foot_force[3 * i + 2];
    last_ratio_[i] = 0.0;
    if (t.foot_in_contact[i] && fn > kLoaded) {
      last_ratio_[i] = std::hypot(t.foot_force[3 * i], t.foot_force[3 * i + 1]) / fn;
      KeepMax(&f_.friction_ratio_max_true[i], last_ratio_[i]);
      at_cone = at_cone || last_ratio_[i] >= kAtTheCone * mu_;
    }
    if (t.utime >= kSettledUs) KeepMin(&f_.normal_force_min_true, t.foot_in_contact[i] ? fn : 0.0);
  }
  if (at_cone) {
    const double now = t.utime * 1e-6;
    if (!slipping_) {
      ++f_.slip_events;
      if (f_.slip_episodes.size() < kMaxSlipEpisodes) f_.slip_episodes.push_back({now, now});
    } else if (f_.slip_episodes.size() == static_cast<size_t>(f_.slip_events)) {
      f_.slip_episodes.back()[1] = now;
    }
    f_.slip_time_s += dt;
    if (!f_.friction_exceed_time_s) f_.friction_exceed_time_s = t.utime * 1e-6;
  }
  slipping_ = at_cone;
}

void ContactFiguresAccumulator::OnDebug(const controller_debug_t& d) {
  ++f_.debug_messages;
  for (int i = 0; i < 4; ++i) {
    KeepMax(&f_.friction_ratio_max_solved[i], d.friction_ratio[i]);
    KeepMin(&f_.normal_force_min_solved, d.normal_force[i]);
  }
  if (d.qp_status == 1) ++f_.qp_fallbacks;
  if (d.qp_status == 2) ++f_.qp_failures;
}

void ContactFiguresAccumulator::OnCommand(const motor_command_t& c) {
  ++f_.commands;
  double ratio = 0.0;
  for (int k = 0; k < kNumMotors; ++k) ratio = std::max(ratio, std::fabs(c.torque[k]) / kMotorTorqueLimit[k]);
  KeepMax(&f_.torque_limit_ratio_max, ratio);
}

void WriteContactFiguresJson(const ContactFigures& f, const char* indent, bool more_follow, std::ostream& o) {
  auto field = [&](const char* name, const auto& value, bool last = false) {
    o << indent << '"' << name << "\": ";
    WriteJson(o, value);
    o << (last ? "\n" : ",\n");
  };
  field("duration_s", f.duration_s);
  field("friction_ratio_max_true", f.friction_ratio_max_true);
  field("friction_ratio_max_solved", f.friction_ratio_max_solved);
  field("friction_exceed_time_s", f.friction_exceed_time_s);
  field("slip_events", f.slip_events);
  field("slip_time_s", f.slip_time_s);
  o << indent << "\"slip_episodes\": ";
  WriteJson(o, f.slip_episodes);
  o << ",\n";
  field("normal_force_min_true", f.normal_force_min_true);
  field("normal_force_min_solved", f.normal_force_min_solved);
  field("torque_limit_ratio_max", f.torque_limit_ratio_max);
  field("qp_fallbacks", f.qp_fallbacks);
  field("qp_failures", f.qp_failures);
  field("debug_messages", f.debug_messages);
  field("commands", f.commands);
  field("truth_samples", f.truth_samples, !more_follow);
}

}  // namespace csb::scenario
