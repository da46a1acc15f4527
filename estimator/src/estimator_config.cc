#include "csb/estimator/estimator_config.h"

#include "csb/yaml_file.h"

#include <cmath>
#include <sstream>

namespace csb::estimator {
namespace {

Eigen::Vector3d Vector3(const YamlFile& r, const std::string& key) {
  const auto a = r.Numbers<3>(key);
  return {a[0], a[1], a[2]};
}

BoardGeometry ReadBoard(const YamlFile& r) {
  BoardGeometry b;
  b.half_length = r.Positive("board.half_length");
  b.wheel_radius = r.Positive("board.wheel_radius");
  b.wheel_track = r.Positive("board.wheel_track");
  b.contact_point_height = r.Number("board.contact_point_height");
  return b;
}

BoardFilterNoise ReadBoardNoise(const YamlFile& r) {
  const std::string s = "board_filter";
  BoardFilterNoise n;
  n.wheel_speed = r.Positive(s + ".wheel_speed_std");
  n.no_slip_lateral = r.Positive(s + ".no_slip_lateral_std");
  n.gyro = r.Positive(s + ".gyro_std");
  n.gyro_bias_walk = r.Positive(s + ".gyro_bias_walk");
  n.acceleration = r.Positive(s + ".acceleration_std");
  n.yaw_acceleration = r.Positive(s + ".yaw_acceleration_std");
  n.pad_encoder = r.Positive(s + ".pad_encoder_std");
  n.pad_acceleration = r.Positive(s + ".pad_acceleration_std");
  n.odometry_drift_per_sqrt_metre = r.Positive(s + ".odometry_drift_per_sqrt_metre");
  return n;
}

PelvisFilterNoise ReadPelvisNoise(const YamlFile& r) {
  const std::string s = "pelvis_filter";
  PelvisFilterNoise n;
  n.gyro = r.Positive(s + ".gyro_std");
  n.accel = r.Positive(s + ".accel_std");
  n.gyro_bias_walk = r.Positive(s + ".gyro_bias_walk");
  n.accel_bias_walk = r.Positive(s + ".accel_bias_walk");
  n.foot_velocity = r.Positive(s + ".foot_velocity_std");
  n.foot_position = r.Positive(s + ".foot_position_std");
  n.foot_heading = r.Positive(s + ".foot_heading_std");
  n.imu_tilt = r.Positive(s + ".imu_tilt_std");
  n.innovation_gate = r.Positive(s + ".innovation_gate");
  n.initial_attitude_std = r.Positive(s + ".initial_attitude_std");
  n.initial_velocity_std = r.Positive(s + ".initial_velocity_std");
  n.initial_position_std = r.Positive(s + ".initial_position_std");
  n.initial_gyro_bias_std = r.Positive(s + ".initial_gyro_bias_std");
  n.initial_accel_bias_std = r.Positive(s + ".initial_accel_bias_std");
  return n;
}

EstimatorConfig ReadEstimatorConfig(const YamlFile& r) {
  if (!r.root().IsMap()) r.Fail("", "top level must be a map");
  EstimatorConfig c;
  c.board = ReadBoard(r);
  c.board_noise = ReadBoardNoise(r);
  c.pelvis_noise = ReadPelvisNoise(r);
  c.imu_position_in_pelvis = Vector3(r, "robot.imu_position_in_pelvis");
  c.pelvis_yaw_offset = r.Number("robot.pelvis_yaw_offset");
  c.contact_deflection_threshold = r.Positive("robot.contact_deflection_threshold");
  c.initial_board_pose = Vector3(r, "start.board_pose");
  c.stale_timeout = r.Positive("health.stale_timeout");
  c.max_velocity_std = r.Positive("health.max_velocity_std");
  return c;
}

}  // namespace

EstimatorConfig ParseEstimatorConfig(const std::string& yaml_text, const std::string& source_name) {
  return ReadEstimatorConfig(YamlFile::Parse(yaml_text, source_name));
}

EstimatorConfig LoadEstimatorConfig(const std::string& path) { return ReadEstimatorConfig(YamlFile::Load(path)); }

std::string DescribeConfig(const EstimatorConfig& c) {
  std::ostringstream o;
  const auto vec = [](const Eigen::Vector3d& v) {
    std::ostringstream s;
    s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return s.str();
  };
  const BoardFilterNoise& b = c.board_noise;
  const PelvisFilterNoise& p = c.pelvis_noise;
  o << "board: {half_length: " << c.board.half_length << ", wheel_radius: " << c.board.wheel_radius
    << ", wheel_track: " << c.board.wheel_track << ", contact_point_height: " << c.board.contact_point_height << "}\n"
    << "board_filter: {wheel_speed_std: " << b.wheel_speed << ", no_slip_lateral_std: " << b.no_slip_lateral
    << ", gyro_std: " << b.gyro << ", gyro_bias_walk: " << b.gyro_bias_walk << ", acceleration_std: "
    << b.acceleration << ", yaw_acceleration_std: " << b.yaw_acceleration << ", pad_encoder_std: " << b.pad_encoder
    << ", pad_acceleration_std: " << b.pad_acceleration
    << ", odometry_drift_per_sqrt_metre: " << b.odometry_drift_per_sqrt_metre << "}\n"
    << "pelvis_filter: {gyro_std: " << p.gyro << ", accel_std: " << p.accel << ", gyro_bias_walk: "
    << p.gyro_bias_walk << ", accel_bias_walk: " << p.accel_bias_walk << ", foot_velocity_std: " << p.foot_velocity
    << ", foot_position_std: " << p.foot_position << ", foot_heading_std: " << p.foot_heading
    << ", imu_tilt_std: " << p.imu_tilt
    << ", innovation_gate: " << p.innovation_gate
    << ", initial_attitude_std: " << p.initial_attitude_std << ", initial_velocity_std: " << p.initial_velocity_std
    << ", initial_position_std: " << p.initial_position_std << ", initial_gyro_bias_std: "
    << p.initial_gyro_bias_std << ", initial_accel_bias_std: " << p.initial_accel_bias_std << "}\n"
    << "robot: {imu_position_in_pelvis: " << vec(c.imu_position_in_pelvis)
    << ", pelvis_yaw_offset: " << c.pelvis_yaw_offset
    << ", contact_deflection_threshold: " << c.contact_deflection_threshold << "}\n"
    << "start: {board_pose: " << vec(c.initial_board_pose) << "}\n"
    << "health: {stale_timeout: " << c.stale_timeout << ", max_velocity_std: " << c.max_velocity_std << "}\n";
  return o.str();
}

}  // namespace csb::estimator
