#include "teleop_keys.h"

#include <algorithm>
#include <cmath>

namespace csb::teleop {

std::optional<Key> KeyDecoder::Feed(uint8_t byte) {
  if (escape_ == 1) {
    escape_ = byte == '[' ? 2 : 0;
    return std::nullopt;
  }
  if (escape_ == 2) {
    escape_ = 0;
    switch (byte) {
      case 'A': return Key::kFaster;
      case 'B': return Key::kSlower;
      case 'C': return Key::kRight;
      case 'D': return Key::kLeft;
      default: return std::nullopt;
    }
  }
  switch (byte) {
    case 27: escape_ = 1; return std::nullopt;
    case 'w': case 'W': return Key::kFaster;
    case 's': case 'S': return Key::kSlower;
    case 'a': case 'A': return Key::kLeft;
    case 'd': case 'D': return Key::kRight;
    case ' ': return Key::kStop;
    case '1': return Key::kDamping;
    case '2': return Key::kStand;
    case '3': return Key::kRide;
    case 'l': case 'L': return Key::kLean;
    case 'q': case 'Q': case 3: return Key::kQuit;  // 3: Ctrl-C in raw mode
    default: return std::nullopt;
  }
}

bool TeleopState::Apply(Key key) {
  switch (key) {
    case Key::kFaster: speed_ = std::min(settings_.max_speed, speed_ + settings_.speed_step); break;
    case Key::kSlower: speed_ = std::max(0.0, speed_ - settings_.speed_step); break;
    case Key::kLeft:
      heading_rate_ = std::min(settings_.max_heading_rate, heading_rate_ + settings_.heading_rate_step);
      break;
    case Key::kRight:
      heading_rate_ = std::max(-settings_.max_heading_rate, heading_rate_ - settings_.heading_rate_step);
      break;
    case Key::kStop: speed_ = heading_rate_ = 0.0; break;
    case Key::kDamping: mode_ = operator_command_t::MODE_DAMPING; break;
    case Key::kStand: mode_ = operator_command_t::MODE_STAND; break;
    case Key::kRide: mode_ = operator_command_t::MODE_RIDE; break;
    case Key::kLean: lean_ = !lean_; break;
    case Key::kQuit: mode_ = operator_command_t::MODE_STAND; return false;
  }
  // Rounding keeps the steps exact after many presses (0.05 * 3 is not 0.15 in binary).
  speed_ = std::round(speed_ * 1000.0) / 1000.0;
  heading_rate_ = std::round(heading_rate_ * 1000.0) / 1000.0;
  if (mode_ != operator_command_t::MODE_RIDE) {
    riding_ = false;
    course_.Drop();
  }
  return true;
}

operator_command_t TeleopState::Command(int64_t utime, double dt, std::optional<BoardPose> board) {
  operator_command_t c{};
  c.utime = utime;
  c.num_path_points = 0;
  c.mode = mode_;
  if (mode_ != operator_command_t::MODE_RIDE) return c;
  if (!riding_) {
    if (!board) {  // nothing to ride on from yet
      c.mode = operator_command_t::MODE_STAND;
      return c;
    }
    heading_ = board->heading;
    riding_ = true;
  }
  heading_ += heading_rate_ * std::clamp(dt, 0.0, 0.1);
  c.speed_loop = true;
  c.heading_loop = true;
  c.lean = lean_;
  c.desired_speed = speed_;
  c.desired_heading = heading_;
  c.desired_heading_rate = heading_rate_;
  // Without a pose (none has come) there is nothing to lay the course through: the heading alone.
  if (settings_.hold_course && board) course_.Update(heading_rate_ != 0.0, *board, heading_, &c);
  return c;
}

}  // namespace csb::teleop
