// Decides which operator commands the controller acts on. The operator's channel is the one input a person (or
// anything else on the network) writes, so a command is taken only when it is well formed (known mode, every
// number finite, path arrays matching their count), in range (speed, heading, lateral position and their rates
// inside what the riding loops can use) and current: stamped within `timeout` of the controller's clock (the
// message time of the newest robot state, the clock the ride planner runs on) and not older than the last command
// taken. Everything else is refused with its reason, for the process status counters.
#pragma once

#include <cstdint>

#include <csb/operator_command_t.hpp>

namespace csb::controller {

enum class OperatorVerdict {
  kAccepted,
  kNoClockYet,        // well formed, but no state has come yet to judge its stamp by: check again after one
  kUnknownMode,
  kNonFinite,
  kOutOfRange,        // speed, heading, lateral or a rate beyond the limits below
  kInconsistentPath,  // negative or huge point count, arrays not of that length
  kStale,             // stamped more than the timeout before the newest state
  kFromTheFuture,     // stamped more than the timeout after the newest state
  kOutOfOrder,        // older than the last command taken
};

const char* ToString(OperatorVerdict verdict);

// to - from in microseconds, in double: message times come from the network and may be anything, so their
// difference must not overflow.
double MicrosBetween(int64_t from, int64_t to);

// What a command may ask for. The speed bound is the riding envelope of the paper's scenarios; the others only
// catch absurd values (a heading of 1e4 rad is hours of turning in the circle scenario).
struct OperatorLimits {
  double max_speed = 1.5;            // m/s, |desired_speed| (signed: backwards riding and braking)
  double max_abs_heading = 1e4;      // rad
  double max_abs_heading_rate = 10;  // rad/s
  double max_abs_lateral = 1e4;      // m
  double max_abs_lateral_rate = 10;  // m/s
  int max_path_points = 10000;
};

// The content checks alone, independent of time.
OperatorVerdict CheckOperatorContent(const operator_command_t& command, const OperatorLimits& limits);

class OperatorCommandGate {
 public:
  explicit OperatorCommandGate(double timeout_s, OperatorLimits limits = {})
      : timeout_us_(timeout_s * 1e6), limits_(limits) {}

  // The controller's clock: message time of the newest robot state.
  void OnStateTime(int64_t utime) {
    state_utime_ = utime;
    have_state_time_ = true;
  }
  // The verdict on one command; an accepted command becomes the newest one taken.
  OperatorVerdict Check(const operator_command_t& command);
  // True once the last command taken is older than the timeout on the controller's clock (the ride planner then
  // stops riding); false while no command was taken.
  bool Expired() const;
  // True while the last command taken is younger than the timeout on the controller's clock: the ride planner
  // rides on it only then. False while no command was taken.
  bool CommandFresh() const;

 private:
  double timeout_us_ = 0;
  OperatorLimits limits_;
  int64_t state_utime_ = 0;
  bool have_state_time_ = false;
  int64_t last_taken_utime_ = 0;
  bool have_taken_ = false;
};

}  // namespace csb::controller
