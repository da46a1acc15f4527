#include "csb/controller/controller_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <csb/snakeboard/parameters_yaml.h>
#include <yaml-cpp/yaml.h>

#include "csb/geometry.h"
#include "csb/yaml_file.h"

namespace csb::controller {

namespace {

// Far more than the balance QP ever needs (tens); a larger value is a typo, not a setting.
constexpr int kMaxQpIterations = 10000;

class Reader {
 public:
  Reader(const YAML::Node& root, std::string path) : root_(root), path_(std::move(path)) {}

  YAML::Node Get(const std::string& dotted) const {
    YAML::Node node = YAML::Clone(root_);
    size_t start = 0;
    while (true) {
      const size_t dot = dotted.find('.', start);
      const std::string key = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!node.IsMap() || !node[key]) throw std::runtime_error(path_ + ": missing field '" + dotted + "'");
      node = node[key];
      if (dot == std::string::npos) return node;
      start = dot + 1;
    }
  }
  double Number(const std::string& key, double min = -INFINITY) const {
    double v;
    try {
      v = Get(key).as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(path_ + ": field '" + key + "' must be a number");
    }
    if (!std::isfinite(v) || v < min)
      throw std::runtime_error(path_ + ": field '" + key + "' must be finite and >= " + std::to_string(min));
    return v;
  }
  template <size_t N>
  std::array<double, N> Array(const std::string& key, double min = -INFINITY) const {
    const YAML::Node node = Get(key);
    if (!node.IsSequence() || node.size() != N)
      throw std::runtime_error(path_ + ": field '" + key + "' must be a list of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) {
      try {
        out[i] = node[i].as<double>();
      } catch (const YAML::Exception&) {
        throw std::runtime_error(path_ + ": field '" + key + "' must be a list of " + std::to_string(N) + " numbers");
      }
      if (!std::isfinite(out[i]) || out[i] < min)
        throw std::runtime_error(path_ + ": field '" + key + "' has a value out of range");
    }
    return out;
  }
  Eigen::Vector3d Vec3(const std::string& key, double min = -INFINITY) const {
    const auto a = Array<3>(key, min);
    return {a[0], a[1], a[2]};
  }
  std::string String(const std::string& key) const {
    try {
      return Get(key).as<std::string>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(path_ + ": field '" + key + "' must be a string");
    }
  }
  // An integer in [min, max]: the bound comes before the conversion, which is undefined out of int's range.
  int Integer(const std::string& key, int min, int max) const {
    const double v = Number(key, min);
    if (v > max)
      throw std::runtime_error(path_ + ": field '" + key + "' must be at most " + std::to_string(max));
    return static_cast<int>(v);
  }

 private:
  YAML::Node root_;
  std::string path_;
};

}  // namespace

ControllerConfig LoadControllerConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile<std::runtime_error>(path);
  const Reader r(root, path);
  ControllerConfig c;
  c.gains.kp_com = r.Vec3("balance.kp_com", 0);
  c.gains.kd_com = r.Vec3("balance.kd_com", 0);
  c.gains.kr = r.Vec3("balance.kr", 0);
  c.gains.dr = r.Vec3("balance.dr", 0);
  c.gains.kp_hip_yaw = r.Number("balance.kp_hip_yaw", 0);
  c.gains.kd_hip_yaw = r.Number("balance.kd_hip_yaw", 0);
  c.gains.joint_damping = r.Array<kMotorsPerLeg>("balance.joint_damping", 0);
  c.weights.wrench = r.Array<6>("weights.wrench", 0);
  c.weights.hip_yaw_torque = r.Number("weights.hip_yaw_torque", 0);
  c.weights.quasi_static = r.Number("weights.quasi_static", 0);
  c.weights.force_norm = r.Number("weights.force_norm", 0);
  c.weights.edge_regularisation = r.Number("weights.edge_regularisation", 1e-12);
  c.weights.torque_regularisation = r.Number("weights.torque_regularisation", 0);
  c.target.com_height = r.Number("target.com_height", 0.3);
  const auto offset = r.Array<2>("target.com_offset");
  c.target.com_offset = {offset[0], offset[1]};
  c.contact.friction_coefficient = r.Number("contact.friction_coefficient", 0.05);
  c.contact.normal_force_min = r.Number("contact.normal_force_min", 0);
  c.contact.normal_force_max = r.Number("contact.normal_force_max", c.contact.normal_force_min);
  c.safety.stale_state_ms = r.Number("safety.stale_state_ms", 0.5);
  c.safety.max_tilt_rad = r.Number("safety.max_tilt_rad", 0.01);
  c.safety.damping_gain = r.Number("safety.damping_gain", 0);
  const std::string compensate = r.String("delay_compensation.enabled");
  if (compensate != "true" && compensate != "false")
    throw std::runtime_error(path + ": 'delay_compensation.enabled' must be true or false");
  c.delay_compensation.enabled = compensate == "true";
  c.delay_compensation.actuation_delay_ms = r.Number("delay_compensation.actuation_delay_ms", 0);
  c.delay_compensation.transport_delay_ms = r.Number("delay_compensation.transport_delay_ms", 0);
  if (c.delay_compensation.actuation_delay_ms + c.delay_compensation.transport_delay_ms > 50)
    throw std::runtime_error(path + ": 'delay_compensation' delays above 50 ms in all: a prediction that far is "
                             "no help to a balance loop");
  c.qp.max_iterations = r.Integer("qp.max_iterations", 1, kMaxQpIterations);
  RideSettings& ride = c.ride;
  ride.frequency = r.Number("ride.frequency", 0.1);
  ride.frequency_max = r.Number("ride.frequency_max", ride.frequency);
  ride.frequency_full_speed = r.Number("ride.frequency_full_speed", 0.05);
  ride.amplitude_max = r.Number("ride.amplitude_max", 0);
  ride.rotor_amplitude_max = r.Number("ride.rotor_amplitude_max", 0);
  ride.rotor_acceleration_max = r.Number("ride.rotor_acceleration_max", 0.01);
  ride.pad_amplitude_max = r.Number("ride.pad_amplitude_max", 0);
  ride.board_yaw_per_rotor = r.Number("ride.board_yaw_per_rotor", 0.01);
  ride.stop_speed = r.Number("ride.stop_speed", 0.001);
  ride.stand_brake_speed = r.Number("ride.stand_brake_speed", ride.stop_speed);
  ride.offset_max = r.Number("ride.offset_max", 0);
  ride.offset_rate = r.Number("ride.offset_rate", 0);
  ride.hip_yaw_limit = r.Number("ride.hip_yaw_limit", 0);
  ride.amplitude_rate = r.Number("ride.amplitude_rate", 0);
  // The swinging pad wiggles the board's path at the gait frequency, too fast to lean into: the feet carry the
  // board's lateral acceleration with the CoM unleaned, so its share of the support polygon's half length over
  // the CoM height (balance) or of mu (friction) bounds it.
  const double swing_budget = r.Number("ride.swing_budget", 0.01);
  if (swing_budget > 1.0) throw std::runtime_error(path + ": 'ride.swing_budget' is a fraction, at most 1");
  const double foot_half_length = r.Number("ride.foot_half_length", 0.01);
  ride.swing_acceleration_max =
      swing_budget * kGravity * std::min(foot_half_length / c.target.com_height, c.contact.friction_coefficient);
  ride.kv = r.Number("ride.kv", 0);
  ride.ki_speed = r.Number("ride.ki_speed", 0);
  ride.k_heading = r.Number("ride.k_heading", 0);
  ride.d_heading = r.Number("ride.d_heading", 0);
  ride.steering_speed_min = r.Number("ride.steering_speed_min", 0.01);
  ride.k_lateral = r.Number("ride.k_lateral", 0);
  ride.d_lateral = r.Number("ride.d_lateral", 0);
  ride.lateral_heading_max = r.Number("ride.lateral_heading_max", 0);
  ride.lean_max = r.Number("ride.lean_max", 0);
  ride.pad_filter_tau = r.Number("ride.pad_filter_tau", 0);
  ride.pad_slip_tau = r.Number("ride.pad_slip_tau", 0.001);
  ride.half_axle_distance = r.Number("ride.half_axle_distance", 0.01);
  ride.operator_timeout = r.Number("ride.operator_timeout", 0.01);
  const std::string front = r.String("ride.front_pad_leg");
  if (front != "left" && front != "right") {
    throw std::runtime_error(path + ": 'ride.front_pad_leg' must be left or right");
  }
  ride.front_pad_left_leg = front == "left";
  if (ride.hip_yaw_limit > kHipYawRange)
    throw std::runtime_error(path + ": 'ride.hip_yaw_limit' exceeds the hip-yaw joint range (" +
                             std::to_string(kHipYawRange) + " rad)");
  c.torque_limit = r.Array<kNumMotors>("torque_limit", 0);
  for (int i = 0; i < kNumMotors; ++i)
    if (c.torque_limit[i] > kMotorTorqueLimit[i])
      throw std::runtime_error(path + ": 'torque_limit' exceeds the drive limit of motor " +
                               std::string(kMotorNames[i]));
  c.urdf_path = r.String("urdf_path");
  if (!c.urdf_path.empty() && c.urdf_path[0] != '/') {
    const size_t slash = path.find_last_of('/');
    c.urdf_path = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + c.urdf_path;
  }
  return c;
}

std::string ApplyFittedSnakeboardParameters(const std::string& path, ControllerConfig* c) {
  snakeboard::Parameters p;
  p.l = c->ride.half_axle_distance;
  const std::string error = snakeboard::LoadParametersYaml(path, &p);
  if (!error.empty()) return error;
  if (!(p.l >= 0.05 && p.l <= 0.5)) return path + ": 'snakeboard.l' must be in [0.05, 0.5] m for this board";
  c->ride.half_axle_distance = p.l;
  return "";
}

}  // namespace csb::controller
