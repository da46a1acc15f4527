// Peaks and counts of the contacts, the torques and the balance QP over one part of a run (upright, or after the
// fall), taken on every message (2 kHz): a peak between two report samples is not missed.
#pragma once

#include <array>
#include <optional>
#include <vector>
#include <ostream>

#include <csb/controller_debug_t.hpp>
#include <csb/ground_truth_t.hpp>
#include <csb/motor_command_t.hpp>

namespace csb::scenario {

struct ContactFigures {
  double duration_s = 0;  // simulated time this part covers
  // |f_t| / f_n from the simulated contact forces, per foot point (L toe, L heel, R toe, R heel); null for a point
  // never loaded (f_n > 5 N).
  std::array<std::optional<double>, 4> friction_ratio_max_true{};
  // The balance QP's forces; null without any controller debug message.
  std::array<std::optional<double>, 4> friction_ratio_max_solved{};
  std::optional<double> friction_exceed_time_s;  // first time a true ratio reached 0.98 mu (sliding)
  int slip_events = 0;     // separate episodes with some point at the cone
  double slip_time_s = 0;  // time with some point at the cone
  // [start, end] of each episode (the first kMaxSlipEpisodes), s: when the feet slid, not only how often.
  std::vector<std::array<double, 2>> slip_episodes;
  std::optional<double> normal_force_min_true;    // after the first second; an unloaded point counts as 0
  std::optional<double> normal_force_min_solved;  // the QP's, from its debug output
  std::optional<double> torque_limit_ratio_max;   // max_k |tau_k| / limit_k over the commands
  int qp_fallbacks = 0;  // debug qp_status 1: iteration bound, the fallback solution used
  int qp_failures = 0;   // debug qp_status 2: infeasible, the previous torques resent
  int debug_messages = 0, commands = 0, truth_samples = 0;
};

// Accumulates ContactFigures; mu is the simulated foot-pad friction the ratios are judged against.
class ContactFiguresAccumulator {
 public:
  static constexpr size_t kMaxSlipEpisodes = 100;
  explicit ContactFiguresAccumulator(double mu) : mu_(mu) {}
  void OnTruth(const ground_truth_t& t);
  void OnDebug(const controller_debug_t& d);
  void OnCommand(const motor_command_t& c);
  const ContactFigures& figures() const { return f_; }
  // The true ratio of each point in the last ground truth (0 when unloaded), for the time series.
  const std::array<double, 4>& last_true_ratio() const { return last_ratio_; }

 private:
  double mu_ = 0;
  ContactFigures f_;
  std::array<double, 4> last_ratio_{};
  bool slipping_ = false;
  int64_t last_utime_ = -1;
};

// Writes the figures as the members of a JSON object (no braces), each line indented by `indent`; with
// more_follow the last member ends with a comma.
void WriteContactFiguresJson(const ContactFigures& f, const char* indent, bool more_follow, std::ostream& o);

}  // namespace csb::scenario
