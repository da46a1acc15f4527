#include "csb/hw_bridge/supervisor_config.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace csb::hw_bridge {
namespace {

// Missing keys and wrong types surface as YAML::Exception with a message naming the key.
YAML::Node Required(const YAML::Node& node, const std::string& key, const std::string& where) {
  YAML::Node child = node[key];
  if (!child) throw YAML::Exception(YAML::Mark::null_mark(), "missing field '" + where + key + "'");
  return child;
}

double NonNegative(const YAML::Node& node, const std::string& key, const std::string& where) {
  const double value = Required(node, key, where).as<double>();
  if (!(value >= 0) || !std::isfinite(value))
    throw YAML::Exception(YAML::Mark::null_mark(), "field '" + where + key + "' must be finite and >= 0");
  return value;
}

PerJointKind ParsePerJointKind(const YAML::Node& root, const std::string& key) {
  const YAML::Node node = Required(root, key, "");
  const std::string where = key + ".";
  return PerJointKind{NonNegative(node, "hip_roll", where), NonNegative(node, "hip_yaw", where),
                      NonNegative(node, "hip_pitch", where), NonNegative(node, "knee", where),
                      NonNegative(node, "toe", where)};
}

std::string Describe(const PerJointKind& v) {
  std::ostringstream s;
  s << "hip_roll " << v.hip_roll << ", hip_yaw " << v.hip_yaw << ", hip_pitch " << v.hip_pitch << ", knee "
    << v.knee << ", toe " << v.toe;
  return s.str();
}

}  // namespace

std::array<double, kNumMotors> PerJointKind::PerMotor() const {
  return {hip_roll, hip_yaw, hip_pitch, knee, toe, hip_roll, hip_yaw, hip_pitch, knee, toe};
}

PerJointKind DriveTorqueLimits() {
  return PerJointKind{kMotorTorqueLimit[kLeftHipRollMotor], kMotorTorqueLimit[kLeftHipYawMotor],
                      kMotorTorqueLimit[kLeftHipPitchMotor], kMotorTorqueLimit[kLeftKneeMotor],
                      kMotorTorqueLimit[kLeftFootMotor]};
}

std::optional<SupervisorConfig> ParseSupervisorConfig(const std::string& yaml_text, std::string* error) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    SupervisorConfig c;
    if (root["torque_limit"]) {  // optional: a narrower clamp than the drives', never a wider one
      c.torque_limit = ParsePerJointKind(root, "torque_limit");
      const auto limit = c.torque_limit.PerMotor();
      for (int m = 0; m < kNumMotors; ++m) {
        if (limit[m] > kMotorTorqueLimit[m]) {
          *error = "field 'torque_limit' exceeds the drive's limit of " + std::string(kMotorNames[m]) + " (" +
                   std::to_string(kMotorTorqueLimit[m]) + " N m, csb/cassie_joints.h)";
          return std::nullopt;
        }
      }
    }
    c.damping = ParsePerJointKind(root, "damping");
    c.velocity_limit = ParsePerJointKind(root, "velocity_limit");
    c.velocity_trip_samples = Required(root, "velocity_trip_samples", "").as<int>();
    const double timeout_ms = NonNegative(root, "command_timeout_ms", "");
    if (timeout_ms > 1000.0) {  // a command timeout is milliseconds, never seconds: and the cast below stays defined
      *error = "field 'command_timeout_ms' must be <= 1000";
      return std::nullopt;
    }
    c.command_timeout_us = static_cast<int64_t>(timeout_ms * 1000.0);
    c.max_command_torque = NonNegative(root, "max_command_torque", "");
    if (c.velocity_trip_samples < 1) {
      *error = "field 'velocity_trip_samples' must be >= 1";
      return std::nullopt;
    }
    return c;
  } catch (const YAML::Exception& e) {
    *error = e.msg;
    return std::nullopt;
  }
}

std::optional<SupervisorConfig> LoadSupervisorConfig(const std::string& path, std::string* error) {
  std::ifstream file(path);
  if (!file) {
    *error = "cannot read config file '" + path + "'";
    return std::nullopt;
  }
  std::stringstream text;
  text << file.rdbuf();
  auto config = ParseSupervisorConfig(text.str(), error);
  if (!config) *error = path + ": " + *error;
  return config;
}

std::string DescribeSupervisorConfig(const SupervisorConfig& c) {
  std::ostringstream s;
  s << "torque_limit [N m]: " << Describe(c.torque_limit) << "\n"
    << "damping [N m s/rad]: " << Describe(c.damping) << "\n"
    << "velocity_limit [rad/s]: " << Describe(c.velocity_limit) << "\n"
    << "velocity_trip_samples: " << c.velocity_trip_samples << "\n"
    << "command_timeout_ms: " << c.command_timeout_us / 1000.0 << "\n"
    << "max_command_torque [N m]: " << c.max_command_torque << "\n";
  return s.str();
}

}  // namespace csb::hw_bridge
