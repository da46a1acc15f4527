#include "sim_config.h"

#include "csb/yaml_file.h"

namespace csb {

SensorNoiseConfig LoadSensorNoiseConfig(const std::string& path) {
  const YamlFile r = YamlFile::Load(path);
  r.Section("sensors");
  SensorNoiseConfig c;
  c.enabled = r.Bool("sensors.enabled");
  c.motor_encoder_resolution = r.AtLeast("sensors.motor_encoder_resolution", 0);
  c.joint_encoder_resolution = r.AtLeast("sensors.joint_encoder_resolution", 0);
  c.joint_encoder_noise = r.AtLeast("sensors.joint_encoder_noise", 0);
  c.motor_velocity_noise = r.AtLeast("sensors.motor_velocity_noise", 0);
  c.gyro_noise = r.AtLeast("sensors.gyro_noise", 0);
  c.accel_noise = r.AtLeast("sensors.accel_noise", 0);
  c.orientation_noise = r.AtLeast("sensors.orientation_noise", 0);
  c.pad_encoder_resolution = r.AtLeast("sensors.pad_encoder_resolution", 0);
  c.wheel_speed_noise = r.AtLeast("sensors.wheel_speed_noise", 0);
  c.torque_delay_steps = r.Integer("sensors.torque_delay_steps", 0, TorqueDelayLine::kMaxDelay);
  return c;
}

}  // namespace csb
