#include "csb/controller/controller_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <csb/snakeboard/parameters_yaml.h>

#include "csb/geometry.h"
#include "csb/yaml_file.h"

namespace csb::controller {

namespace {

// Far more than the balance QP ever needs (tens); a larger value is a typo, not a setting.
constexpr int kMaxQpIterations = 10000;

Eigen::Vector3d Vec3(const YamlFile& r, const std::string& key, double min) {
  const auto a = r.Numbers<3>(key, min);
  return {a[0], a[1], a[2]};
}

}  // namespace

ControllerConfig LoadControllerConfig(const std::string& path) {
  const YamlFile r = YamlFile::Load(path);
  ControllerConfig c;
  c.gains.kp_com = Vec3(r, "balance.kp_com", 0);
  c.gains.kd_com = Vec3(r, "balance.kd_com", 0);
  c.gains.kr = Vec3(r, "balance.kr", 0);
  c.gains.dr = Vec3(r, "balance.dr", 0);
  c.gains.kp_hip_yaw = r.AtLeast("balance.kp_hip_yaw", 0);
  c.gains.kd_hip_yaw = r.AtLeast("balance.kd_hip_yaw", 0);
  c.gains.joint_damping = r.Numbers<kMotorsPerLeg>("balance.joint_damping", 0);
  c.weights.wrench = r.Numbers<6>("weights.wrench", 0);
  c.weights.hip_yaw_torque = r.AtLeast("weights.hip_yaw_torque", 0);
  c.weights.quasi_static = r.AtLeast("weights.quasi_static", 0);
  c.weights.force_norm = r.AtLeast("weights.force_norm", 0);
  c.weights.edge_regularisation = r.AtLeast("weights.edge_regularisation", 1e-12);
  c.weights.torque_regularisation = r.AtLeast("weights.torque_regularisation", 0);
  c.target.com_height = r.AtLeast("target.com_height", 0.3);
  const auto offset = r.Numbers<2>("target.com_offset");
  c.target.com_offset = {offset[0], offset[1]};
  c.contact.friction_coefficient = r.AtLeast("contact.friction_coefficient", 0.05);
  c.contact.friction_margin = r.Number("contact.friction_margin", 0.1, 1.0);
  c.contact.normal_force_min = r.AtLeast("contact.normal_force_min", 0);
  c.contact.normal_force_max = r.AtLeast("contact.normal_force_max", c.contact.normal_force_min);
  c.safety.stale_state_ms = r.AtLeast("safety.stale_state_ms", 0.5);
  c.safety.max_tilt_rad = r.AtLeast("safety.max_tilt_rad", 0.01);
  c.safety.damping_gain = r.AtLeast("safety.damping_gain", 0);
  c.delay_compensation.enabled = r.Bool("delay_compensation.enabled");
  c.delay_compensation.actuation_delay_ms = r.AtLeast("delay_compensation.actuation_delay_ms", 0);
  const std::string transport = r.String("delay_compensation.transport_delay");
  if (transport != "measured" && transport != "configured")
    r.Fail("delay_compensation.transport_delay", "must be measured or configured");
  c.delay_compensation.transport_delay_measured = transport == "measured";
  c.delay_compensation.transport_delay_ms = r.AtLeast("delay_compensation.transport_delay_ms", 0);
  if (c.delay_compensation.actuation_delay_ms + c.delay_compensation.transport_delay_ms > kMaxPredictionHorizonMs)
    r.Fail("delay_compensation", "delays above " + YamlFile::FormatNumber(kMaxPredictionHorizonMs) +
                                     " ms in all: a prediction that far is no help to a balance loop");
  c.delay_compensation.rate_gain_tuned_delay_ms = r.Number("delay_compensation.rate_gain_tuned_delay_ms", 0.1, 50);
  c.qp.max_iterations = r.Integer("qp.max_iterations", 1, kMaxQpIterations);
  RideSettings& ride = c.ride;
  ride.frequency = r.AtLeast("ride.frequency", 0.1);
  ride.frequency_max = r.AtLeast("ride.frequency_max", ride.frequency);
  ride.brake_frequency_max = r.AtLeast("ride.brake_frequency_max", ride.frequency);
  ride.frequency_full_speed = r.AtLeast("ride.frequency_full_speed", 0.05);
  ride.amplitude_max = r.AtLeast("ride.amplitude_max", 0);
  ride.rotor_amplitude_max = r.AtLeast("ride.rotor_amplitude_max", 0);
  ride.rotor_acceleration_max = r.AtLeast("ride.rotor_acceleration_max", 0.01);
  ride.sway_anticipation = r.Number("ride.sway_anticipation", 0.0, 1.0);
  const auto fade = r.Numbers<2>("ride.sway_fade_horizon_ms", 0);
  if (!(fade[1] > fade[0])) r.Fail("ride.sway_fade_horizon_ms", "the second horizon must be beyond the first");
  ride.sway_fade_horizon_ms[0] = fade[0], ride.sway_fade_horizon_ms[1] = fade[1];
  ride.com_height = c.target.com_height;
  ride.pad_amplitude_max = r.AtLeast("ride.pad_amplitude_max", 0);
  ride.brake_pad_amplitude_max = r.AtLeast("ride.brake_pad_amplitude_max", 0);
  ride.board_yaw_per_rotor = r.AtLeast("ride.board_yaw_per_rotor", 0.01);
  ride.stop_speed = r.AtLeast("ride.stop_speed", 0.001);
  ride.stand_brake_speed = r.AtLeast("ride.stand_brake_speed", ride.stop_speed);
  ride.offset_max = r.AtLeast("ride.offset_max", 0);
  ride.offset_rate = r.AtLeast("ride.offset_rate", 0);
  ride.hip_yaw_limit = r.AtLeast("ride.hip_yaw_limit", 0);
  ride.amplitude_rate = r.AtLeast("ride.amplitude_rate", 0);
  // The swinging pad wiggles the board's path at the gait frequency, too fast to lean into: the feet carry the
  // board's lateral acceleration with the CoM unleaned, so its share of the support polygon's half length over
  // the CoM height (balance) or of mu (friction) bounds it.
  const double swing_budget = r.AtLeast("ride.swing_budget", 0.01);
  if (swing_budget > 1.0) r.Fail("ride.swing_budget", "a fraction, at most 1");
  const double foot_half_length = r.AtLeast("ride.foot_half_length", 0.01);
  ride.swing_acceleration_max =
      swing_budget * kGravity * std::min(foot_half_length / c.target.com_height, c.contact.friction_coefficient);
  ride.kv = r.AtLeast("ride.kv", 0);
  ride.ki_speed = r.AtLeast("ride.ki_speed", 0);
  ride.k_heading = r.AtLeast("ride.k_heading", 0);
  ride.d_heading = r.AtLeast("ride.d_heading", 0);
  ride.steering_speed_min = r.AtLeast("ride.steering_speed_min", 0.01);
  ride.k_lateral = r.AtLeast("ride.k_lateral", 0);
  ride.d_lateral = r.AtLeast("ride.d_lateral", 0);
  ride.lateral_heading_max = r.AtLeast("ride.lateral_heading_max", 0);
  ride.lean_max = r.AtLeast("ride.lean_max", 0);
  ride.pad_filter_tau = r.AtLeast("ride.pad_filter_tau", 0);
  ride.pad_slip_tau = r.AtLeast("ride.pad_slip_tau", 0.001);
  ride.half_axle_distance = r.AtLeast("ride.half_axle_distance", 0.01);
  ride.operator_timeout = r.AtLeast("ride.operator_timeout", 0.01);
  const std::string front = r.String("ride.front_pad_leg");
  if (front != "left" && front != "right") r.Fail("ride.front_pad_leg", "must be left or right");
  ride.front_pad_left_leg = front == "left";
  if (ride.hip_yaw_limit > kHipYawRange)
    r.Fail("ride.hip_yaw_limit", "exceeds the hip-yaw joint range (" + YamlFile::FormatNumber(kHipYawRange) + " rad)");
  c.bindings.friction_coefficient = r.AtLeast("bindings.friction_coefficient", 0.05);
  c.bindings.swing_acceleration_max = r.AtLeast("bindings.swing_acceleration_max", 0.01);
  c.bindings.rotor_acceleration_max = r.AtLeast("bindings.rotor_acceleration_max", 0.01);
  auto pad_swing = [&r](const std::string& key) {  // a pad's half swing: within the hip-yaw joint's range
    const double v = r.AtLeast(key, 0);
    if (v > kHipYawRange) r.Fail(key, "exceeds the hip-yaw joint range");
    return v;
  };
  c.bindings.pad_amplitude_max = pad_swing("bindings.pad_amplitude_max");
  c.bindings.brake_pad_amplitude_max = pad_swing("bindings.brake_pad_amplitude_max");
  c.bindings.frequency = r.AtLeast("bindings.frequency", 0.1);
  c.bindings.frequency_max = r.AtLeast("bindings.frequency_max", c.bindings.frequency);
  c.bindings.brake_frequency_max = r.AtLeast("bindings.brake_frequency_max", c.bindings.frequency);
  c.torque_limit = r.Numbers<kNumMotors>("torque_limit", 0);
  for (int i = 0; i < kNumMotors; ++i)
    if (c.torque_limit[i] > kMotorTorqueLimit[i])
      r.Fail("torque_limit", "exceeds the drive limit of motor " + std::string(kMotorNames[i]));
  c.urdf_path = r.String("urdf_path");
  if (!c.urdf_path.empty() && c.urdf_path[0] != '/') {
    const size_t slash = path.find_last_of('/');
    c.urdf_path = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + c.urdf_path;
  }
  return c;
}

void UseBindings(ControllerConfig* c) {
  c->contact.friction_coefficient = c->bindings.friction_coefficient;
  c->ride.swing_acceleration_max = c->bindings.swing_acceleration_max;
  c->ride.rotor_acceleration_max = c->bindings.rotor_acceleration_max;
  c->ride.pad_amplitude_max = c->bindings.pad_amplitude_max;
  c->ride.brake_pad_amplitude_max = c->bindings.brake_pad_amplitude_max;
  c->ride.frequency = c->bindings.frequency;
  c->ride.frequency_max = c->bindings.frequency_max;
  c->ride.brake_frequency_max = c->bindings.brake_frequency_max;
}

std::string ApplyFittedSnakeboardParameters(const std::string& path, ControllerConfig* c) {
  snakeboard::Parameters p;
  p.l = c->ride.half_axle_distance;
  const std::string error = snakeboard::LoadParametersYaml(path, &p);
  if (!error.empty()) return error;
  if (!(p.l >= 0.05 && p.l <= 0.5))
    return ConfigError(path, "snakeboard.l", "must be in [0.05, 0.5] m for this board").what();
  c->ride.half_axle_distance = p.l;
  return "";
}

}  // namespace csb::controller
