#include "radio_map.h"

#include <algorithm>
#include <cmath>

namespace csb::operator_radio {

const char* RadioFaultName(RadioFault fault) {
  switch (fault) {
    case RadioFault::kNone: return "none";
    case RadioFault::kSignalLost: return "radio signal lost";
    case RadioFault::kNonFiniteChannel: return "radio channel not finite";
    case RadioFault::kRobotSilent: return "no robot output";
    case RadioFault::kRideNotArmed: return "ride refused: move the mode switch out of ride first";
    case RadioFault::kNoBoardHeading: return "ride refused: no board state yet";
  }
  return "unknown";
}

SwitchMode RadioMap::ReadSwitch(double value, double threshold) {
  if (value < -threshold) return SwitchMode::kDamping;
  if (value > threshold) return SwitchMode::kRide;
  return SwitchMode::kStand;
}

double RadioMap::ApplyDeadband(double value, double deadband) {
  const double magnitude = std::fabs(value);
  if (!(magnitude > deadband)) return 0.0;
  return std::copysign(std::min(1.0, (magnitude - deadband) / (1.0 - deadband)), value);
}

double RadioMap::SpeedLimit(double knob) const {
  const double fraction = std::clamp(0.5 * (knob + 1.0), 0.0, 1.0);
  return config_.speed_limit_min + fraction * (config_.speed_limit_max - config_.speed_limit_min);
}

RadioFault RadioMap::Check(const RadioReading* reading) {
  RadioFault link = RadioFault::kNone;
  if (reading == nullptr) {
    link = RadioFault::kRobotSilent;
  } else if (!reading->signal_good) {
    link = RadioFault::kSignalLost;
  } else {
    for (double v : reading->channel) {
      if (!std::isfinite(v)) link = RadioFault::kNonFiniteChannel;
    }
  }
  if (link == RadioFault::kNonFiniteChannel) ++counters_.non_finite_readings;
  if (link != last_link_fault_) {
    if (link == RadioFault::kSignalLost) ++counters_.signal_losses;
    if (link == RadioFault::kRobotSilent) ++counters_.robot_silences;
    last_link_fault_ = link;
  }
  return link;
}

operator_command_t StandCommand(int64_t utime) {
  operator_command_t c{};
  c.utime = utime;
  c.mode = operator_command_t::MODE_STAND;
  c.num_path_points = 0;
  return c;
}

operator_command_t RadioMap::Stand(int64_t utime) {
  riding_ = false;
  course_.Drop();
  speed_ = 0.0;
  return StandCommand(utime);
}

// A centred turn stick holds a straight course through the board (csb/held_course.h), not the heading alone.
void RadioMap::HoldCourse(double turn, const BoardPose& board, operator_command_t* c) {
  if (config_.hold_course) course_.Update(turn != 0.0, board, heading_, c);
}

operator_command_t RadioMap::Update(const RadioReading* reading, std::optional<BoardPose> board, double dt,
                                    int64_t utime) {
  ++counters_.updates;
  dt = std::clamp(dt, 0.0, 0.1);  // a stalled process must not turn a stick into a jump
  fault_ = Check(reading);
  if (fault_ != RadioFault::kNone) {
    armed_ = false;
    return Stand(utime);
  }
  const auto& ch = reading->channel;
  const SwitchMode mode = ReadSwitch(ch[config_.channels.mode], config_.switch_threshold);
  if (mode != SwitchMode::kRide) armed_ = true;
  if (mode == SwitchMode::kDamping) {
    operator_command_t c = Stand(utime);
    c.mode = operator_command_t::MODE_DAMPING;
    return c;
  }
  if (mode == SwitchMode::kStand) return Stand(utime);
  if (!armed_ || !board) {
    fault_ = armed_ ? RadioFault::kNoBoardHeading : RadioFault::kRideNotArmed;
    ++counters_.refused_rides;
    return Stand(utime);
  }
  if (!riding_) heading_ = board->heading;  // ride on from where the board points
  riding_ = true;

  speed_limit_ = SpeedLimit(ch[config_.channels.speed_limit]);
  const double stick = ApplyDeadband(ch[config_.channels.speed], config_.deadband);
  const double target = std::max(0.0, stick) * speed_limit_;
  const double rate = stick < 0 ? config_.braking : config_.acceleration;
  speed_ += std::clamp(target - speed_, -rate * dt, config_.acceleration * dt);
  speed_ = std::clamp(speed_, 0.0, speed_limit_);  // turning the knob down takes effect at once
  const double turn = -ApplyDeadband(ch[config_.channels.heading_rate], config_.deadband) * config_.heading_rate_max;
  heading_ += turn * dt;

  operator_command_t c{};
  c.utime = utime;
  c.mode = operator_command_t::MODE_RIDE;
  c.speed_loop = true;
  c.heading_loop = true;
  c.lateral_loop = false;
  c.lean = ch[config_.channels.lean] > 0.0;
  c.desired_speed = speed_;
  c.desired_heading = heading_;
  c.desired_heading_rate = turn;
  c.num_path_points = 0;
  HoldCourse(turn, *board, &c);
  return c;
}

}  // namespace csb::operator_radio
