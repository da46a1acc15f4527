// Limits of the safety supervisor, read from YAML (hw_bridge/config/hw_bridge.yaml); every field is required but
// torque_limit, whose default is the drives' own limits (kMotorTorqueLimit, csb/cassie_joints.h) and which may only
// narrow them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "csb/cassie_joints.h"

namespace csb::hw_bridge {

// One value per actuated joint kind, the same on both legs.
struct PerJointKind {
  double hip_roll = 0;
  double hip_yaw = 0;
  double hip_pitch = 0;
  double knee = 0;
  double toe = 0;

  // Expanded to the 10 motors (kMotor* order).
  std::array<double, kNumMotors> PerMotor() const;
};

// The drives' joint-side torque limits, from the one table of csb/cassie_joints.h (the legs are symmetric).
PerJointKind DriveTorqueLimits();

struct SupervisorConfig {
  PerJointKind torque_limit = DriveTorqueLimits();  // N m, clamp of every command: at most the drives' limits
  PerJointKind damping{8, 8, 8, 8, 2};              // N m s/rad of the fallback: tau = -damping * velocity
  PerJointKind velocity_limit{12, 12, 9, 9, 12};    // rad/s, trip level
  int velocity_trip_samples = 5;       // consecutive robot samples over the limit that trip
  int64_t command_timeout_us = 10000;  // no command for this long -> damping
  double max_command_torque = 500;     // |torque| beyond this marks a command out of range (not clamped)
};

// Parses YAML text; std::nullopt with the reason in *error, "SOURCE: KEY: REASON" (csb/config_error.h).
std::optional<SupervisorConfig> ParseSupervisorConfig(const std::string& yaml_text, std::string* error,
                                                      const std::string& source = "hw_bridge config");
std::optional<SupervisorConfig> LoadSupervisorConfig(const std::string& path, std::string* error);

// One line per field, for the start-up log.
std::string DescribeSupervisorConfig(const SupervisorConfig& config);

}  // namespace csb::hw_bridge
