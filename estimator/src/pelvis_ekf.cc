#include "csb/estimator/pelvis_ekf.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "csb/estimator/kalman_update.h"
#include "csb/estimator/so3.h"

namespace csb::estimator {
namespace {

constexpr int kTheta = 0, kVel = 3, kPos = 6, kGyroBias = 9, kAccelBias = 12;
const Eigen::Vector3d kGravityInWorld(0.0, 0.0, -kGravity);  // m/s^2

// Contact points per foot: (toe, heel) of the left foot, then of the right foot.
constexpr int kFootPoints[2][2] = {{kLeftToePoint, kLeftHeelPoint}, {kRightToePoint, kRightHeelPoint}};

}  // namespace

PelvisEkf::PelvisEkf(const PelvisFilterNoise& noise, const Eigen::Vector3d& imu_position_in_pelvis)
    : noise_(noise), imu_position_(imu_position_in_pelvis) {}

void PelvisEkf::Initialise(const Eigen::Matrix3d& pelvis_orientation, const Eigen::Vector3d& pelvis_position) {
  rotation_ = pelvis_orientation;
  position_ = pelvis_position + rotation_ * imu_position_;
  velocity_.setZero();
  gyro_bias_.setZero();
  accel_bias_.setZero();
  last_gyro_.setZero();
  gated_samples_ = 0;
  foot_heading_known_ = {false, false};
  cov_.setZero();
  const auto set_block = [this](int start, double std) {
    cov_.block<3, 3>(start, start) = std * std * Eigen::Matrix3d::Identity();
  };
  set_block(kTheta, noise_.initial_attitude_std);
  set_block(kVel, noise_.initial_velocity_std);
  set_block(kPos, noise_.initial_position_std);
  set_block(kGyroBias, noise_.initial_gyro_bias_std);
  set_block(kAccelBias, noise_.initial_accel_bias_std);
  initialised_ = true;
}

void PelvisEkf::Propagate(double dt, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
  last_gyro_ = gyro;
  const Eigen::Vector3d omega = gyro - gyro_bias_;
  const Eigen::Vector3d force = accel - accel_bias_;
  const Eigen::Vector3d world_accel = rotation_ * force + kGravityInWorld;

  // Error dynamics linearised about the state before the step.
  Covariance f = Covariance::Identity();
  f.block<3, 3>(kTheta, kTheta) = ExpSO3(-omega * dt);
  f.block<3, 3>(kTheta, kGyroBias) = -dt * Eigen::Matrix3d::Identity();
  f.block<3, 3>(kVel, kTheta) = -dt * rotation_ * Skew(force);
  f.block<3, 3>(kVel, kAccelBias) = -dt * rotation_;
  f.block<3, 3>(kPos, kVel) = dt * Eigen::Matrix3d::Identity();

  position_ += dt * velocity_ + 0.5 * dt * dt * world_accel;
  velocity_ += dt * world_accel;
  rotation_ = rotation_ * ExpSO3(omega * dt);
  rotation_ = Eigen::Quaterniond(rotation_).normalized().toRotationMatrix();  // keep it a rotation

  cov_ = f * cov_ * f.transpose();
  // The sensor noise values are per sample, so one step adds (sigma dt)^2 to angle and velocity.
  const double angle_var = std::pow(noise_.gyro * dt, 2);
  const double velocity_var = std::pow(noise_.accel * dt, 2);
  for (int i = 0; i < 3; ++i) {
    cov_(kTheta + i, kTheta + i) += angle_var;
    cov_(kVel + i, kVel + i) += velocity_var;
    cov_(kGyroBias + i, kGyroBias + i) += noise_.gyro_bias_walk * noise_.gyro_bias_walk * dt;
    cov_(kAccelBias + i, kAccelBias + i) += noise_.accel_bias_walk * noise_.accel_bias_walk * dt;
  }
}

int PelvisEkf::FuseContacts(const ContactKinematics& kin, const JointVector& joint_velocity,
                            const std::array<bool, kNumContactPoints>& contact, const PadMotion& pads) {
  int rejected = 0, velocity_rejected = 0, velocity_accepted = 0;
  const double gate = gated_samples_ >= kMaxGatedSamples ? std::numeric_limits<double>::infinity()
                                                         : noise_.innovation_gate;
  Eigen::Vector3d foot_centre[2];
  for (int foot = 0; foot < 2; ++foot) {
    foot_centre[foot] = 0.5 * (kin.position[kFootPoints[foot][0]] + kin.position[kFootPoints[foot][1]]);
  }
  const Eigen::Vector3d board_axis(std::cos(pads.board_heading), std::sin(pads.board_heading), 0.0);
  const bool left_on_front = board_axis.dot(rotation_ * (foot_centre[0] - foot_centre[1])) > 0.0;

  for (int foot = 0; foot < 2; ++foot) {
    const int pad = (foot == 0) == left_on_front ? 1 : 0;
    bool loaded = false;
    for (int point : kFootPoints[foot]) {
      if (!contact[point]) continue;
      loaded = true;
      const Eigen::Vector3d rho = kin.position[point] - imu_position_;
      const Eigen::Vector3d leg_velocity = kin.jacobian[point] * joint_velocity;
      Eigen::Vector3d offset = rotation_ * (kin.position[point] - foot_centre[foot]);
      offset.z() = 0.0;
      const Eigen::Vector3d pad_velocity =
          pads.hinge_velocity[pad] + pads.yaw_rate[pad] * Eigen::Vector3d(-offset.y(), offset.x(), 0.0);
      (FusePointVelocity(rho, leg_velocity, pad_velocity, gate) ? velocity_accepted : velocity_rejected)++;
    }
    if (!loaded) continue;
    if (!FuseFootPosition(foot_centre[foot] - imu_position_, pads.hinge_position[pad], gate)) ++rejected;
    const Eigen::Vector3d heel_to_toe = kin.position[kFootPoints[foot][0]] - kin.position[kFootPoints[foot][1]];
    if (!FuseFootHeading(foot, heel_to_toe, pads.pad_heading[pad], gate)) ++rejected;
  }
  gated_samples_ = (velocity_rejected > 0 && velocity_accepted == 0) ? gated_samples_ + 1 : 0;
  return rejected + velocity_rejected;
}

bool PelvisEkf::FusePointVelocity(const Eigen::Vector3d& rho, const Eigen::Vector3d& relative_velocity,
                                  const Eigen::Vector3d& measured_velocity, double gate) {
  const Eigen::Vector3d omega = last_gyro_ - gyro_bias_;
  const Eigen::Vector3d body_velocity = omega.cross(rho) + relative_velocity;
  const Eigen::Vector3d residual = measured_velocity - (velocity_ + rotation_ * body_velocity);
  Eigen::Matrix<double, 3, kErrorDim> h = Eigen::Matrix<double, 3, kErrorDim>::Zero();
  h.block<3, 3>(0, kTheta) = -rotation_ * Skew(body_velocity);
  h.block<3, 3>(0, kVel).setIdentity();
  h.block<3, 3>(0, kGyroBias) = rotation_ * Skew(rho);
  const Eigen::Matrix3d noise = noise_.foot_velocity * noise_.foot_velocity * Eigen::Matrix3d::Identity();
  ErrorVector dx;
  if (!VectorKalmanUpdate<kErrorDim, 3>(h, residual, noise, gate, &cov_, &dx)) return false;
  Inject(dx);
  return true;
}

bool PelvisEkf::FuseFootPosition(const Eigen::Vector3d& rho, const Eigen::Vector3d& measured_position,
                                 double gate) {
  const Eigen::Vector3d residual = measured_position - (position_ + rotation_ * rho);
  Eigen::Matrix<double, 3, kErrorDim> h = Eigen::Matrix<double, 3, kErrorDim>::Zero();
  h.block<3, 3>(0, kTheta) = -rotation_ * Skew(rho);
  h.block<3, 3>(0, kPos).setIdentity();
  const Eigen::Matrix3d noise = noise_.foot_position * noise_.foot_position * Eigen::Matrix3d::Identity();
  ErrorVector dx;
  if (!VectorKalmanUpdate<kErrorDim, 3>(h, residual, noise, gate, &cov_, &dx)) return false;
  Inject(dx);
  return true;
}

// The IMU output is trusted as given (bad samples are flagged by the IMU and dropped before), so no gate: a filter
// whose attitude drifted is pulled back rather than locked out.
void PelvisEkf::FuseImuTilt(const Eigen::Matrix3d& imu_orientation) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d predicted = rotation_.transpose() * up;
  const Eigen::Vector3d residual = imu_orientation.transpose() * up - predicted;
  Eigen::Matrix<double, 3, kErrorDim> h = Eigen::Matrix<double, 3, kErrorDim>::Zero();
  h.block<3, 3>(0, kTheta) = Skew(predicted);  // R^T z = Exp(-d_theta) R_hat^T z
  const Eigen::Matrix3d noise = noise_.imu_tilt * noise_.imu_tilt * Eigen::Matrix3d::Identity();
  ErrorVector dx;
  if (VectorKalmanUpdate<kErrorDim, 3>(h, residual, noise, std::numeric_limits<double>::infinity(), &cov_, &dx)) {
    Inject(dx);
  }
}

bool PelvisEkf::FuseFootHeading(int foot, const Eigen::Vector3d& heel_to_toe, double pad_heading, double gate) {
  const Eigen::Vector3d w = rotation_ * heel_to_toe;
  const double horizontal2 = w.x() * w.x() + w.y() * w.y();
  if (horizontal2 < 1e-4) return true;  // foot nearly vertical: no heading to measure
  const double heading = std::atan2(w.y(), w.x());
  if (!foot_heading_known_[foot]) {
    foot_heading_offset_[foot] = WrapAngle(heading - pad_heading);
    foot_heading_known_[foot] = true;
    return true;
  }
  const Eigen::Matrix<double, 1, 1> residual(WrapAngle(pad_heading + foot_heading_offset_[foot] - heading));
  // heading(R_hat Exp(d) a) ~ heading(w) + dh/dw (-R_hat [a]x d).
  const Eigen::RowVector3d dh_dw(-w.y() / horizontal2, w.x() / horizontal2, 0.0);
  Eigen::Matrix<double, 1, kErrorDim> h = Eigen::Matrix<double, 1, kErrorDim>::Zero();
  h.block<1, 3>(0, kTheta) = -dh_dw * rotation_ * Skew(heel_to_toe);
  const Eigen::Matrix<double, 1, 1> noise(noise_.foot_heading * noise_.foot_heading);
  ErrorVector dx;
  if (!VectorKalmanUpdate<kErrorDim, 1>(h, residual, noise, gate, &cov_, &dx)) return false;
  Inject(dx);
  return true;
}

void PelvisEkf::Inject(const ErrorVector& dx) {
  rotation_ = rotation_ * ExpSO3(dx.segment<3>(kTheta));
  velocity_ += dx.segment<3>(kVel);
  position_ += dx.segment<3>(kPos);
  gyro_bias_ += dx.segment<3>(kGyroBias);
  accel_bias_ += dx.segment<3>(kAccelBias);
}

bool PelvisEkf::Healthy(double max_velocity_std) const {
  if (!rotation_.allFinite() || !velocity_.allFinite() || !position_.allFinite() || !gyro_bias_.allFinite() ||
      !accel_bias_.allFinite() || !cov_.allFinite()) {
    return false;
  }
  return velocity_std().maxCoeff() < max_velocity_std;
}

Eigen::Vector3d PelvisEkf::pelvis_position() const { return position_ - rotation_ * imu_position_; }

Eigen::Vector3d PelvisEkf::pelvis_velocity() const {
  return velocity_ - rotation_ * angular_velocity().cross(imu_position_);
}

Eigen::Vector3d PelvisEkf::position_std() const { return cov_.diagonal().segment<3>(kPos).cwiseSqrt(); }
Eigen::Vector3d PelvisEkf::velocity_std() const { return cov_.diagonal().segment<3>(kVel).cwiseSqrt(); }

}  // namespace csb::estimator
