// The robot's radio as the operator's commands: the mode switch, the sticks, the lean switch and the speed knob of
// robot_output_t.radio_channel become operator_command_t, with a deadband on the sticks, a speed ramp (braking
// with the stick pulled back) and the heading integrated from the turn stick; with the turn stick centred the course
// is held as a straight path laid through the board along that heading. Loss of the radio link, a
// non-finite channel or a silent robot means stop and stand; riding again then needs the mode switch to be seen
// out of its ride position first, so that the robot never sets off by itself when the link comes back. No I/O
// (at 50 Hz, outside the real-time loops; a held course's two path points are the command's only allocation): the
// operator process and the tests drive it directly.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include <csb/operator_command_t.hpp>

#include "csb/held_course.h"
#include "radio_map_config.h"

namespace csb::operator_radio {

inline constexpr int kRadioChannels = 16;

// What one robot sample says about the radio.
struct RadioReading {
  bool signal_good = false;  // both links: transmitter -> receiver, receiver -> medulla
  std::array<double, kRadioChannels> channel{};
};

enum class SwitchMode { kDamping, kStand, kRide };

using csb::BoardPose;  // the estimator's board pose (csb/held_course.h)
using csb::kHeldCourseLength;

// A stand command at utime: zero speed, every loop off, no path.
operator_command_t StandCommand(int64_t utime);

// Why the map is not obeying the switches (kNone when it is).
enum class RadioFault { kNone, kSignalLost, kNonFiniteChannel, kRobotSilent, kRideNotArmed, kNoBoardHeading };
const char* RadioFaultName(RadioFault fault);

struct RadioMapCounters {
  uint64_t updates = 0;
  uint64_t signal_losses = 0;         // transitions into a lost link
  uint64_t non_finite_readings = 0;   // samples with a NaN/inf channel
  uint64_t robot_silences = 0;        // transitions into a silent robot
  uint64_t refused_rides = 0;         // updates asking to ride while not armed (or with no board heading)
};

class RadioMap {
 public:
  explicit RadioMap(const RadioMapConfig& config) : config_(config) {}

  // One update, dt seconds after the previous one. reading is null when the robot has been silent for longer than
  // the timeout; board is the estimator's board pose, when one has come. utime stamps the command (the robot's
  // clock, as the controller judges it).
  operator_command_t Update(const RadioReading* reading, std::optional<BoardPose> board, double dt, int64_t utime);

  RadioFault fault() const { return fault_; }
  const RadioMapCounters& counters() const { return counters_; }
  double desired_speed() const { return speed_; }
  double speed_limit() const { return speed_limit_; }

  // The three-position switch, a stick past its deadband, the knob as a speed limit (all pure functions).
  static SwitchMode ReadSwitch(double value, double threshold);
  static double ApplyDeadband(double value, double deadband);
  double SpeedLimit(double knob) const;

 private:
  operator_command_t Stand(int64_t utime);
  RadioFault Check(const RadioReading* reading);
  void HoldCourse(double turn, const BoardPose& board, operator_command_t* c);

  RadioMapConfig config_;
  RadioMapCounters counters_;
  RadioFault fault_ = RadioFault::kNone;
  RadioFault last_link_fault_ = RadioFault::kNone;
  bool armed_ = false;    // the mode switch has been seen out of ride with a good link
  bool riding_ = false;
  double speed_ = 0.0;    // m/s, the ramped desired speed
  double speed_limit_ = 0.0;
  double heading_ = 0.0;  // rad, unwrapped desired heading while riding
  HeldCourse course_;     // the straight course of a centred turn stick
};

}  // namespace csb::operator_radio
