// The last stage between the controller's command and the motors. It clamps torques to conservative limits,
// falls back to damping when commands stop, are invalid or a joint runs away, and honours the radio's
// safe-torque-off. It keeps no clock of its own: every call carries the bridge's message time (utime, us).
#pragma once

#include <array>
#include <cstdint>

#include <csb/motor_command_t.hpp>
#include <csb/robot_output_t.hpp>

#include "csb/cassie_joints.h"
#include "csb/hw_bridge/supervisor_config.h"

namespace csb::hw_bridge {

// In order of precedence, highest last.
enum class SupervisorMode : int {
  kNoCommand = 0,      // no valid command yet: damping
  kCommand,            // the controller's command, clamped
  kCommandTimeout,     // no command for command_timeout: damping
  kInvalidCommand,     // the newest command had NaN or out-of-range values: damping until a valid one
  kVelocityTrip,       // a joint over its speed limit for N consecutive samples: damping, latched
  kSafeTorqueOff,      // radio channel[8] < 1 (or no robot sample yet): zero torque
};
inline constexpr int kNumSupervisorModes = 6;
const char* SupervisorModeName(SupervisorMode mode);

struct SupervisorCounters {
  std::array<uint64_t, kNumSupervisorModes> entered{};  // transitions into each mode
  uint64_t transitions = 0;
  uint64_t commands = 0;            // commands offered
  uint64_t invalid_commands = 0;    // NaN, out of range, unknown mode
  uint64_t reordered_commands = 0;  // utime older than the last accepted command: dropped
  uint64_t clamped_torques = 0;     // motor values cut to the torque limit
  uint64_t non_finite_outputs = 0;  // output values forced to zero (e.g. NaN velocity under damping)
};

class SafetySupervisor {
 public:
  explicit SafetySupervisor(const SupervisorConfig& config);

  // A controller command arriving at now_utime.
  void OnCommand(const csb::motor_command_t& command, int64_t now_utime);

  // A new robot sample: the velocity trip counts samples, the stop switch and velocities are kept.
  void OnRobotOutput(const csb::robot_output_t& output);

  // The mode at now_utime and the torques to send (joint side N m, kMotor* order), always finite and within
  // the torque limits.
  SupervisorMode Step(int64_t now_utime, std::array<double, kNumMotors>* torque);

  SupervisorMode mode() const { return mode_; }
  const SupervisorCounters& counters() const { return counters_; }

 private:
  bool IsValid(const csb::motor_command_t& command) const;
  SupervisorMode Decide(int64_t now_utime) const;
  void Damping(const std::array<double, kNumMotors>& gain, std::array<double, kNumMotors>* torque) const;
  void Clamp(std::array<double, kNumMotors>* torque);

  std::array<double, kNumMotors> torque_limit_{};
  std::array<double, kNumMotors> damping_{};
  std::array<double, kNumMotors> velocity_limit_{};
  int velocity_trip_samples_ = 0;
  int64_t command_timeout_us_ = 0;
  double max_command_torque_ = 0;

  SupervisorMode mode_ = SupervisorMode::kSafeTorqueOff;
  SupervisorCounters counters_;

  bool has_command_ = false;
  bool invalid_pending_ = false;
  int64_t command_arrival_utime_ = 0;
  csb::motor_command_t command_;

  bool torque_enabled_ = false;  // radio channel[8] >= 1 in the newest sample
  bool tripped_ = false;
  std::array<int, kNumMotors> over_velocity_run_{};
  std::array<double, kNumMotors> velocity_{};
};

}  // namespace csb::hw_bridge
