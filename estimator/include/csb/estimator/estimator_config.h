// Typed configuration of the estimator, read from YAML (estimator/config/estimator.yaml). Every field is required;
// a missing or out-of-range field is a ConfigError before anything runs. Units: SI, radians.
#pragma once

#include <Eigen/Core>
#include <string>

#include "csb/config_error.h"

namespace csb::estimator {

using ConfigError = csb::ConfigError;  // "FILE: KEY: REASON"

// Geometry of the snakeboard, as in models/snakeboard.xml.
struct BoardGeometry {
  double half_length = 0.0;            // l: board centre to each pad hinge, m
  double wheel_radius = 0.0;           // m
  double wheel_track = 0.0;            // distance between the two wheels of one axle, m
  double contact_point_height = 0.0;   // height of the foot contact points above the ground on the pads, m
};

// Noise and model parameters of the board filter (one-sigma values).
struct BoardFilterNoise {
  double wheel_speed = 0.0;            // per wheel, rad/s
  double no_slip_lateral = 0.0;        // lateral axle velocity allowed by the no-slip constraint, m/s
  double gyro = 0.0;                   // board yaw-rate gyro, rad/s
  double gyro_bias_walk = 0.0;         // rad/s per sqrt(s)
  double acceleration = 0.0;           // planar acceleration of the board centre (process noise), m/s^2
  double yaw_acceleration = 0.0;       // rad/s^2
  double pad_encoder = 0.0;            // rad
  double pad_acceleration = 0.0;       // pad angular acceleration (process noise), rad/s^2
  double odometry_drift_per_sqrt_metre = 0.0;  // extra position random walk per travelled distance, m/sqrt(m)
};

// Noise of the pelvis EKF.
struct PelvisFilterNoise {
  double gyro = 0.0;                   // rad/s per sample
  double accel = 0.0;                  // m/s^2 per sample
  double gyro_bias_walk = 0.0;         // rad/s per sqrt(s)
  double accel_bias_walk = 0.0;        // m/s^2 per sqrt(s)
  double foot_velocity = 0.0;          // contact-point velocity relative to the pad, m/s
  double foot_position = 0.0;          // foot centre offset from its pad hinge, m
  double foot_heading = 0.0;           // heading of a loaded foot's heel-to-toe line relative to its pad, rad
  double imu_tilt = 0.0;               // roll and pitch of the IMU's own orientation output, rad
  double innovation_gate = 0.0;        // chi-square gate of one 3-D measurement (reject above)
  double initial_attitude_std = 0.0;   // rad
  double initial_velocity_std = 0.0;   // m/s
  double initial_position_std = 0.0;   // m
  double initial_gyro_bias_std = 0.0;  // rad/s
  double initial_accel_bias_std = 0.0; // m/s^2
};

struct EstimatorConfig {
  BoardGeometry board;
  BoardFilterNoise board_noise;
  PelvisFilterNoise pelvis_noise;
  Eigen::Vector3d imu_position_in_pelvis = Eigen::Vector3d::Zero();  // IMU site, pelvis frame, m
  double pelvis_yaw_offset = 0.0;        // pelvis yaw minus board heading in the nominal stance (psi = 0), rad
  double contact_deflection_threshold = 0.0;  // |shin| + |heel| spring deflection above which a foot is loaded, rad
  Eigen::Vector3d initial_board_pose = Eigen::Vector3d::Zero();  // x, y, theta at start
  double stale_timeout = 0.0;            // s without a sample (message or wall time) before STALE_INPUT
  double max_velocity_std = 0.0;         // pelvis velocity std above which the filter counts as diverged, m/s
};

// Reads and checks a config file; throws ConfigError naming the file and field.
EstimatorConfig LoadEstimatorConfig(const std::string& path);
// Same from YAML text (tests).
EstimatorConfig ParseEstimatorConfig(const std::string& yaml_text, const std::string& source_name);
// The resolved config as YAML text, logged at start.
std::string DescribeConfig(const EstimatorConfig& config);

}  // namespace csb::estimator
