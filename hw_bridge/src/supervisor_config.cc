#include "csb/hw_bridge/supervisor_config.h"

#include <limits>
#include <sstream>

#include "csb/yaml_file.h"

namespace csb::hw_bridge {
namespace {

PerJointKind ReadPerJointKind(const YamlFile& r, const std::string& key) {
  r.Section(key);
  return PerJointKind{r.AtLeast(key + ".hip_roll", 0), r.AtLeast(key + ".hip_yaw", 0),
                      r.AtLeast(key + ".hip_pitch", 0), r.AtLeast(key + ".knee", 0), r.AtLeast(key + ".toe", 0)};
}

SupervisorConfig ReadSupervisorConfig(const YamlFile& r) {
  SupervisorConfig c;
  if (r.Has("torque_limit")) {  // optional: a narrower clamp than the drives', never a wider one
    c.torque_limit = ReadPerJointKind(r, "torque_limit");
    const auto limit = c.torque_limit.PerMotor();
    for (int m = 0; m < kNumMotors; ++m) {
      if (limit[m] > kMotorTorqueLimit[m])
        r.Fail("torque_limit", "exceeds the drive's limit of " + std::string(kMotorNames[m]) + " (" +
                                   YamlFile::FormatNumber(kMotorTorqueLimit[m]) + " N m, csb/cassie_joints.h)");
    }
  }
  c.damping = ReadPerJointKind(r, "damping");
  c.velocity_limit = ReadPerJointKind(r, "velocity_limit");
  c.velocity_trip_samples = r.Integer("velocity_trip_samples", 1, std::numeric_limits<int>::max());
  // A command timeout is milliseconds, never seconds: and the cast below stays defined.
  c.command_timeout_us = static_cast<int64_t>(r.Number("command_timeout_ms", 0, 1000) * 1000.0);
  c.max_command_torque = r.AtLeast("max_command_torque", 0);
  return c;
}

// The config `read` returns, or std::nullopt with the reason in *error.
template <class Read>
std::optional<SupervisorConfig> Checked(Read read, std::string* error) {
  try {
    return ReadSupervisorConfig(read());
  } catch (const ConfigError& e) {
    *error = e.what();
    return std::nullopt;
  }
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

std::optional<SupervisorConfig> ParseSupervisorConfig(const std::string& yaml_text, std::string* error,
                                                      const std::string& source) {
  return Checked([&] { return YamlFile::Parse(yaml_text, source); }, error);
}

std::optional<SupervisorConfig> LoadSupervisorConfig(const std::string& path, std::string* error) {
  return Checked([&] { return YamlFile::Load(path); }, error);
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
