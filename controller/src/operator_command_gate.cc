#include "csb/controller/operator_command_gate.h"

#include <cmath>

namespace csb::controller {
namespace {

// Finite (NaN fails the comparison) and within +-bound.
bool Within(double value, double bound) { return std::fabs(value) <= bound; }

bool AllFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

double MicrosBetween(int64_t from, int64_t to) { return static_cast<double>(to) - static_cast<double>(from); }

bool OperatorCommandGate::Expired() const {
  return have_taken_ && have_state_time_ && MicrosBetween(last_taken_utime_, state_utime_) > timeout_us_;
}

bool OperatorCommandGate::CommandFresh() const {
  return have_taken_ && have_state_time_ && MicrosBetween(last_taken_utime_, state_utime_) < timeout_us_;
}

const char* ToString(OperatorVerdict verdict) {
  switch (verdict) {
    case OperatorVerdict::kAccepted: return "accepted";
    case OperatorVerdict::kNoClockYet: return "no state yet to judge its time by";
    case OperatorVerdict::kUnknownMode: return "unknown mode";
    case OperatorVerdict::kNonFinite: return "non-finite value";
    case OperatorVerdict::kOutOfRange: return "value out of range";
    case OperatorVerdict::kInconsistentPath: return "path arrays inconsistent with their count";
    case OperatorVerdict::kStale: return "stale";
    case OperatorVerdict::kFromTheFuture: return "stamped in the future";
    case OperatorVerdict::kOutOfOrder: return "older than the last command taken";
  }
  return "unknown";
}

OperatorVerdict CheckOperatorContent(const operator_command_t& c, const OperatorLimits& limits) {
  if (c.mode < operator_command_t::MODE_IDLE || c.mode > operator_command_t::MODE_RIDE)
    return OperatorVerdict::kUnknownMode;
  const double numbers[] = {c.desired_speed, c.desired_heading, c.desired_heading_rate, c.desired_lateral,
                            c.desired_lateral_rate};
  for (double v : numbers)
    if (!std::isfinite(v)) return OperatorVerdict::kNonFinite;
  if (!Within(c.desired_speed, limits.max_speed) || !Within(c.desired_heading, limits.max_abs_heading) ||
      !Within(c.desired_heading_rate, limits.max_abs_heading_rate) ||
      !Within(c.desired_lateral, limits.max_abs_lateral) || !Within(c.desired_lateral_rate, limits.max_abs_lateral_rate))
    return OperatorVerdict::kOutOfRange;
  if (c.num_path_points < 0 || c.num_path_points > limits.max_path_points ||
      c.path_x.size() != static_cast<size_t>(c.num_path_points) ||
      c.path_y.size() != static_cast<size_t>(c.num_path_points))
    return OperatorVerdict::kInconsistentPath;
  if (!AllFinite(c.path_x) || !AllFinite(c.path_y)) return OperatorVerdict::kNonFinite;
  for (int i = 0; i < c.num_path_points; ++i)
    if (!Within(c.path_x[i], limits.max_abs_lateral) || !Within(c.path_y[i], limits.max_abs_lateral))
      return OperatorVerdict::kOutOfRange;
  return OperatorVerdict::kAccepted;
}

OperatorVerdict OperatorCommandGate::Check(const operator_command_t& command) {
  const OperatorVerdict content = CheckOperatorContent(command, limits_);
  if (content != OperatorVerdict::kAccepted) return content;
  if (!have_state_time_) return OperatorVerdict::kNoClockYet;
  const double lead_us = MicrosBetween(state_utime_, command.utime);
  if (lead_us < -timeout_us_) return OperatorVerdict::kStale;
  if (lead_us > timeout_us_) return OperatorVerdict::kFromTheFuture;
  if (have_taken_ && command.utime < last_taken_utime_) return OperatorVerdict::kOutOfOrder;
  last_taken_utime_ = command.utime;
  have_taken_ = true;
  return OperatorVerdict::kAccepted;
}

}  // namespace csb::controller
