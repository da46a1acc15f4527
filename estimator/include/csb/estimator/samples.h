// Transport-free inputs and outputs of the estimator. The LCM adapters (lcm_adapters.h) fill and read these.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "csb/cassie_joints.h"

namespace csb::estimator {

using JointVector = Eigen::Matrix<double, kNumLegJoints, 1>;
using MotorVector = Eigen::Matrix<double, kNumMotors, 1>;
using EncoderVector = Eigen::Matrix<double, kNumEncoders, 1>;
using SpringVector = Eigen::Matrix<double, kNumSprings, 1>;

// One raw sample of the robot (the estimator's share of robot_output_t).
struct RobotSample {
  int64_t utime = 0;
  int64_t seq = 0;
  MotorVector motor_position = MotorVector::Zero();    // joint side, rad, kMotor* order
  MotorVector motor_velocity = MotorVector::Zero();
  EncoderVector encoder_position = EncoderVector::Zero();  // kEncoder* order
  EncoderVector encoder_velocity = EncoderVector::Zero();
  bool imu_good = true;
  Eigen::Vector4d imu_orientation_wxyz{1.0, 0.0, 0.0, 0.0};  // used only to initialise roll and pitch
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();    // IMU frame (= pelvis axes), rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();   // specific force, IMU frame, m/s^2
  bool transport_delay_measured = false;  // the bridge's transport delay measure, passed on to the controller
  int32_t transport_delay_us = 0;
};

// One frame of the board's sensor node.
struct BoardSample {
  int64_t utime = 0;
  int64_t seq = 0;
  double pad_angle_back = 0.0;    // phi_b, rad
  double pad_angle_front = 0.0;   // phi_f, rad
  Eigen::Vector4d wheel_speed = Eigen::Vector4d::Zero();  // back-left, back-right, front-left, front-right, rad/s
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();         // board frame, rad/s
};

// Estimated robot state (fields of robot_state_t).
struct RobotState {
  int64_t utime = 0;
  int64_t sample_seq = 0;
  Eigen::Vector3d pelvis_position = Eigen::Vector3d::Zero();       // world, m
  Eigen::Quaterniond pelvis_orientation = Eigen::Quaterniond::Identity();  // pelvis in world
  Eigen::Vector3d pelvis_velocity = Eigen::Vector3d::Zero();       // world, m/s
  Eigen::Vector3d pelvis_angular_velocity = Eigen::Vector3d::Zero();  // pelvis frame, rad/s
  JointVector joint_position = JointVector::Zero();
  JointVector joint_velocity = JointVector::Zero();
  SpringVector spring_deflection = SpringVector::Zero();
  std::array<bool, kNumContactPoints> foot_contact{};
  Eigen::Vector3d pelvis_position_std = Eigen::Vector3d::Zero();
  Eigen::Vector3d pelvis_velocity_std = Eigen::Vector3d::Zero();
  bool transport_delay_measured = false;  // from the robot sample it was estimated from
  int32_t transport_delay_us = 0;
};

// Estimated planar board state (fields of board_state_t).
struct BoardState {
  int64_t utime = 0;
  int64_t sample_seq = 0;
  double x = 0.0, y = 0.0, theta = 0.0;
  double psi = 0.0, phi_b = 0.0, phi_f = 0.0;
  double xd = 0.0, yd = 0.0, thetad = 0.0;
  double psid = 0.0, phi_bd = 0.0, phi_fd = 0.0;
  double speed = 0.0;
  double distance_travelled = 0.0;
  double position_std = 0.0;
};

}  // namespace csb::estimator
