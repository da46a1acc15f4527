// The teleop's keyboard: bytes from a terminal in raw mode decoded into keys (arrow keys arrive as escape
// sequences), and the keys turned into what the operator asks for: mode, speed, turn rate, lean; with no turn the
// course is held as a straight path through the board, as the radio holds it (csb/held_course.h).
#pragma once

#include <cstdint>
#include <optional>

#include <csb/operator_command_t.hpp>

#include "csb/held_course.h"

namespace csb::teleop {

enum class Key { kFaster, kSlower, kLeft, kRight, kStop, kDamping, kStand, kRide, kLean, kQuit };

// Feeds one byte at a time; returns a key when one is complete. Unknown bytes and sequences are ignored.
class KeyDecoder {
 public:
  std::optional<Key> Feed(uint8_t byte);

 private:
  int escape_ = 0;  // bytes of an escape sequence seen so far: ESC, '[', then the final letter
};

struct TeleopSettings {
  double speed_step = 0.05;         // m/s per key press
  double max_speed = 1.0;           // m/s
  double heading_rate_step = 0.05;  // rad/s per key press
  double max_heading_rate = 0.4;    // rad/s
  bool hold_course = true;          // with no turn, hold a straight course (a path), not the heading alone
};

// What the keys have asked for so far, and the command it makes.
class TeleopState {
 public:
  explicit TeleopState(TeleopSettings settings = {}) : settings_(settings) {}

  // Returns false for the quit key (the caller stands the robot and leaves).
  bool Apply(Key key);

  // The command at `utime` (the estimator's clock), dt seconds after the previous one. board: the estimator's
  // board pose, whose heading a ride starts from and through which a held course is laid; without it a ride
  // request stands.
  operator_command_t Command(int64_t utime, double dt, std::optional<BoardPose> board);

  int8_t mode() const { return mode_; }
  double speed() const { return speed_; }
  double heading_rate() const { return heading_rate_; }
  double heading() const { return heading_; }
  bool lean() const { return lean_; }

 private:
  TeleopSettings settings_;
  int8_t mode_ = operator_command_t::MODE_STAND;
  double speed_ = 0.0;
  double heading_rate_ = 0.0;  // rad/s, positive turns left
  double heading_ = 0.0;
  bool riding_ = false;  // the heading has been taken from the board
  bool lean_ = true;
  HeldCourse course_;
};

}  // namespace csb::teleop
