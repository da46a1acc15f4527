// What the robot's target PC does with the command packets before the drives see them: the newest command is
// held; 10 ms without a packet zeroes the inputs; the safe-torque-off switch (radio channel[8]) zeroes them
// whatever comes. Every change of state is time-stamped, so a test can tell when the robot stopped obeying.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <csb/cassie_joints.h>

namespace csb::robot_emulator {

enum class InputState : uint8_t {
  kNoCommand = 0,     // no packet yet: zero
  kCommand = 1,       // the newest packet's torques
  kTimeout = 2,       // no packet for longer than the timeout: zero
  kSafeTorqueOff = 3  // the switch is engaged: zero
};
const char* InputStateName(InputState state);

struct InputTransition {
  int64_t time_us = 0;  // monotonic
  InputState state = InputState::kNoCommand;
};

struct InputGateCounters {
  uint64_t commands = 0;
  uint64_t non_finite_commands = 0;  // any NaN/inf torque zeroes the whole packet
  uint64_t timeouts = 0;             // entries into kTimeout
  uint64_t transitions = 0;
  uint64_t transitions_not_recorded = 0;  // beyond the fixed log
};

class RobotInputGate {
 public:
  static constexpr size_t kMaxTransitions = 64;

  explicit RobotInputGate(int64_t timeout_us);

  void OnCommand(int64_t now_us, const std::array<float, kNumMotors>& torque);

  // The torques passed to the drives now, after the timeout and the switch.
  const std::array<double, kNumMotors>& Update(int64_t now_us, bool safe_torque_off);

  InputState state() const { return state_; }
  int64_t last_command_us() const { return last_command_us_; }
  const InputGateCounters& counters() const { return counters_; }
  size_t transition_count() const { return transition_count_; }
  const InputTransition& transition(size_t i) const { return transitions_[i]; }

 private:
  void Enter(int64_t now_us, InputState state);

  int64_t timeout_us_ = 0;
  InputState state_ = InputState::kNoCommand;
  int64_t last_command_us_ = -1;
  std::array<double, kNumMotors> command_{};
  std::array<double, kNumMotors> output_{};
  InputGateCounters counters_;
  std::array<InputTransition, kMaxTransitions> transitions_{};
  size_t transition_count_ = 0;
};

}  // namespace csb::robot_emulator
