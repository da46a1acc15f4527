// Error-state EKF of the pelvis, propagated by the IMU and corrected by leg kinematics relative to the board.
//
// Nominal state: orientation R (pelvis in world), velocity v and position p of the IMU site (world), gyro bias
// b_g and accelerometer bias b_a (IMU frame = pelvis axes). Tracking the IMU site rather than the pelvis origin
// makes the accelerometer integrate exactly, with no lever-arm terms; pelvis outputs are shifted back.
// Error state (15): d_theta (right perturbation, R = R_hat Exp(d_theta)), dv, dp, db_g, db_a.
//
// Measurements, for each loaded foot: every contact point moves with the pad it stands on,
//   v + R (omega x rho_i + J_i qd) = v_hinge + Omega_pad z x (R (r_i - c_foot))_xy,
// with rho_i = r_i - r_imu, and the foot centre sits above its pad hinge,
//   p + R (c_foot - r_imu) = hinge (at the contact-point height).
// A foot belongs to the pad that is further along the board axis in its direction.
// A loaded foot does not turn on its pad: the heading of its heel-to-toe line, R (r_toe - r_heel), keeps the
// offset from the pad heading (theta + phi) it had when the foot was first loaded after initialisation. This ties
// the pelvis yaw to the pads directly (the foot positions alone see it through a 0.27 m lever only).
// The IMU's own orientation output gives the tilt: the world vertical seen in the IMU frame, R_imu^T z = R^T z.
// Its yaw is not used (it drifts on the robot); with the tilt measured, the gyro bias on the horizontal axes is
// observable and the attitude no longer depends on the leg model.
// Each 3-D measurement passes a chi-square gate (slips, bad contact flags); after kMaxGatedSamples consecutive
// samples with every velocity measurement rejected the gate opens for one sample, so a filter that drifted away recovers.
#pragma once

#include <csb/eigen_init.h>
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "csb/estimator/estimator_config.h"
#include "csb/estimator/leg_kinematics.h"

namespace csb::estimator {

// Motion of the two pads (back, front) in the world, as the board estimator sees it.
struct PadMotion {
  double board_heading = 0.0;
  // At contact-point height, world.
  std::array<Eigen::Vector3d, 2> hinge_position = csb::ZeroArray<Eigen::Vector3d, 2>();
  std::array<Eigen::Vector3d, 2> hinge_velocity = csb::ZeroArray<Eigen::Vector3d, 2>();  // world
  std::array<double, 2> yaw_rate{};                 // board yaw rate + pad angle rate
  std::array<double, 2> pad_heading{};              // board heading + pad angle, rad
};

class PelvisEkf {
 public:
  static constexpr int kErrorDim = 15;
  static constexpr int kMaxGatedSamples = 100;
  using Covariance = Eigen::Matrix<double, kErrorDim, kErrorDim>;
  using ErrorVector = Eigen::Matrix<double, kErrorDim, 1>;

  PelvisEkf(const PelvisFilterNoise& noise, const Eigen::Vector3d& imu_position_in_pelvis);

  // Starts at rest with the given pelvis pose and the configured initial uncertainties.
  void Initialise(const Eigen::Matrix3d& pelvis_orientation, const Eigen::Vector3d& pelvis_position);
  // IMU step over dt seconds (dt > 0) with the raw gyro and specific force.
  void Propagate(double dt, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel);
  // Kinematic updates for the loaded feet. Returns the number of 3-D measurements rejected by the gate.
  int FuseContacts(const ContactKinematics& kinematics, const JointVector& joint_velocity,
                   const std::array<bool, kNumContactPoints>& contact, const PadMotion& pads);

  // Roll and pitch from the IMU's orientation output (IMU in world; only the direction of the vertical is used).
  void FuseImuTilt(const Eigen::Matrix3d& imu_orientation);

  bool initialised() const { return initialised_; }
  // True while every state is finite and the velocity uncertainty is below max_velocity_std.
  bool Healthy(double max_velocity_std) const;

  Eigen::Matrix3d orientation() const { return rotation_; }
  Eigen::Vector3d pelvis_position() const;
  Eigen::Vector3d pelvis_velocity() const;
  Eigen::Vector3d angular_velocity() const { return last_gyro_ - gyro_bias_; }  // pelvis frame
  Eigen::Vector3d gyro_bias() const { return gyro_bias_; }
  Eigen::Vector3d accel_bias() const { return accel_bias_; }
  Eigen::Vector3d position_std() const;
  Eigen::Vector3d velocity_std() const;
  const Covariance& covariance() const { return cov_; }

 private:
  // Each returns true when the measurement was accepted.
  bool FusePointVelocity(const Eigen::Vector3d& rho, const Eigen::Vector3d& relative_velocity,
                         const Eigen::Vector3d& measured_velocity, double gate);
  bool FuseFootPosition(const Eigen::Vector3d& rho, const Eigen::Vector3d& measured_position, double gate);
  bool FuseFootHeading(int foot, const Eigen::Vector3d& heel_to_toe, double pad_heading, double gate);
  void Inject(const ErrorVector& dx);

  PelvisFilterNoise noise_;
  Eigen::Vector3d imu_position_ = Eigen::Vector3d::Zero();
  bool initialised_ = false;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();   // IMU site, world
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();   // IMU site, world
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  Covariance cov_ = Covariance::Identity();
  int gated_samples_ = 0;  // consecutive samples whose measurements were all rejected
  std::array<bool, 2> foot_heading_known_{};
  std::array<double, 2> foot_heading_offset_{};  // foot heading - pad heading, learnt at the first loaded sample
};

}  // namespace csb::estimator
