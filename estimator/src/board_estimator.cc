#include "csb/estimator/board_estimator.h"

#include <algorithm>
#include <cmath>

#include "csb/estimator/kalman_update.h"
#include "csb/estimator/so3.h"

namespace csb::estimator {
namespace {

// A sample gap longer than this is a sensor outage, not motion: the filter coasts over at most this much.
constexpr double kMaxStep = 0.05;
// Velocity errors of the odometry are correlated over about this time, so their variance feeds the pose
// covariance as a random walk of this correlation time rather than as white noise (which would vanish at 2 kHz).
constexpr double kVelocityErrorCorrelationTime = 1.0;

}  // namespace

BoardEstimator::BoardEstimator(const BoardGeometry& geometry, const BoardFilterNoise& noise)
    : geometry_(geometry),
      noise_(noise),
      pads_{AngleRateFilter(noise.pad_encoder, noise.pad_acceleration),
            AngleRateFilter(noise.pad_encoder, noise.pad_acceleration)} {
  Reset(Eigen::Vector3d::Zero());
}

void BoardEstimator::Reset(const Eigen::Vector3d& pose) {
  initialised_ = false;
  last_utime_ = 0;
  velocity_state_.setZero();
  velocity_cov_ = Matrix4::Identity();  // 1 m/s, 1 rad/s before the first sample
  velocity_cov_(3, 3) = 0.01 * 0.01;    // gyro bias prior: 0.01 rad/s
  position_ = pose.head<2>();
  theta_ = pose.z();
  pose_cov_.setZero();
  distance_ = 0.0;
}

bool BoardEstimator::Update(const BoardSample& sample) {
  if (!initialised_) {
    pads_[kBackPad].Reset(sample.pad_angle_back);
    pads_[kFrontPad].Reset(sample.pad_angle_front);
  } else if (sample.utime <= last_utime_) {
    return false;
  }
  const double dt = initialised_ ? std::min(1e-6 * static_cast<double>(sample.utime - last_utime_), kMaxStep) : 0.0;
  const Eigen::Vector2d previous_velocity = world_velocity();
  const double previous_yaw_rate = yaw_rate();

  pads_[kBackPad].Update(dt, sample.pad_angle_back);
  pads_[kFrontPad].Update(dt, sample.pad_angle_front);
  Predict(dt);
  FuseAxle(kBackPad, sample);
  FuseAxle(kFrontPad, sample);
  const Eigen::Matrix<double, 1, 4> gyro_row(0.0, 0.0, 1.0, 1.0);
  ScalarKalmanUpdate<4>(gyro_row, sample.gyro.z() - gyro_row.dot(velocity_state_), noise_.gyro * noise_.gyro,
                        &velocity_state_, &velocity_cov_);
  if (initialised_) IntegratePose(dt, previous_velocity, previous_yaw_rate);

  initialised_ = true;
  last_utime_ = sample.utime;
  return true;
}

void BoardEstimator::Predict(double dt) {
  if (dt <= 0.0) return;
  const double qa = noise_.acceleration * noise_.acceleration * dt;
  velocity_cov_(0, 0) += qa;
  velocity_cov_(1, 1) += qa;
  velocity_cov_(2, 2) += noise_.yaw_acceleration * noise_.yaw_acceleration * dt;
  velocity_cov_(3, 3) += noise_.gyro_bias_walk * noise_.gyro_bias_walk * dt;
}

// With the pad at angle phi and the axle at s*l on the board axis (s = -1 back, +1 front), the axle moves in the
// board frame at (u, w + s l omega); no slip leaves only the component along (cos phi, sin phi). Each wheel, at
// -+track/2 across the axle, rolls at that speed -+ track/2 times the axle's yaw rate omega + phi_dot.
void BoardEstimator::FuseAxle(Pad pad, const BoardSample& sample) {
  const double side = pad == kBackPad ? -1.0 : 1.0;
  const double phi = pads_[pad].angle();
  const double phi_rate = pads_[pad].rate();
  const double c = std::cos(phi), s = std::sin(phi);
  const double l = geometry_.half_length;
  const double half_track = 0.5 * geometry_.wheel_track;
  const double r = geometry_.wheel_radius;

  const Eigen::Matrix<double, 1, 4> lateral(-s, c, side * l * c, 0.0);
  const double lateral_var = noise_.no_slip_lateral * noise_.no_slip_lateral;
  ScalarKalmanUpdate<4>(lateral, -lateral.dot(velocity_state_), lateral_var, &velocity_state_, &velocity_cov_);

  const double wheel_var = r * r * noise_.wheel_speed * noise_.wheel_speed + half_track * half_track *
                           pads_[pad].rate_variance();
  const int left = pad == kBackPad ? 0 : 2;
  const Eigen::Matrix<double, 1, 4> left_row(c, s, side * l * s - half_track, 0.0);
  const Eigen::Matrix<double, 1, 4> right_row(c, s, side * l * s + half_track, 0.0);
  const double left_z = r * sample.wheel_speed[left] + half_track * phi_rate;
  const double right_z = r * sample.wheel_speed[left + 1] - half_track * phi_rate;
  ScalarKalmanUpdate<4>(left_row, left_z - left_row.dot(velocity_state_), wheel_var, &velocity_state_,
                        &velocity_cov_);
  ScalarKalmanUpdate<4>(right_row, right_z - right_row.dot(velocity_state_), wheel_var, &velocity_state_,
                        &velocity_cov_);
}

void BoardEstimator::IntegratePose(double dt, const Eigen::Vector2d& previous_velocity, double previous_yaw_rate) {
  const Eigen::Vector2d mean_velocity = 0.5 * (previous_velocity + world_velocity());
  position_ += dt * mean_velocity;
  theta_ = WrapAngle(theta_ + 0.5 * dt * (previous_yaw_rate + yaw_rate()));
  const double step_length = dt * mean_velocity.norm();
  distance_ += step_length;

  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -dt * mean_velocity.y();
  f(1, 2) = dt * mean_velocity.x();
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();  // d(pose rate) / d(u, w, omega)
  g.topLeftCorner<2, 2>() = Rot2(theta_);
  g(2, 2) = 1.0;
  const Eigen::Matrix3d rate_cov = g * velocity_cov_.topLeftCorner<3, 3>() * g.transpose();
  pose_cov_ = f * pose_cov_ * f.transpose() + (kVelocityErrorCorrelationTime * dt) * rate_cov;
  const double drift = noise_.odometry_drift_per_sqrt_metre;
  pose_cov_(0, 0) += drift * drift * step_length;
  pose_cov_(1, 1) += drift * drift * step_length;
}

Eigen::Vector2d BoardEstimator::world_velocity() const { return Rot2(theta_) * body_velocity(); }

double BoardEstimator::position_std() const { return std::sqrt(pose_cov_(0, 0) + pose_cov_(1, 1)); }
double BoardEstimator::heading_std() const { return std::sqrt(pose_cov_(2, 2)); }
double BoardEstimator::yaw_rate_std() const { return std::sqrt(velocity_cov_(2, 2)); }

Eigen::Vector2d BoardEstimator::HingePosition(Pad pad) const {
  const double side = pad == kBackPad ? -1.0 : 1.0;
  return position_ + side * geometry_.half_length * Eigen::Vector2d(std::cos(theta_), std::sin(theta_));
}

Eigen::Vector2d BoardEstimator::HingeVelocity(Pad pad) const {
  const double side = pad == kBackPad ? -1.0 : 1.0;
  const Eigen::Vector2d body(velocity_state_[0], velocity_state_[1] + side * geometry_.half_length * yaw_rate());
  return Rot2(theta_) * body;
}

void BoardEstimator::Fill(BoardState* out) const {
  out->x = position_.x();
  out->y = position_.y();
  out->theta = theta_;
  out->phi_b = pads_[kBackPad].angle();
  out->phi_f = pads_[kFrontPad].angle();
  const Eigen::Vector2d v = world_velocity();
  out->xd = v.x();
  out->yd = v.y();
  out->thetad = yaw_rate();
  out->phi_bd = pads_[kBackPad].rate();
  out->phi_fd = pads_[kFrontPad].rate();
  // Along the board's heading, forward (towards the front pad) positive: a board rolling back is slow, not fast.
  out->speed = v.x() * std::cos(theta_) + v.y() * std::sin(theta_);
  out->distance_travelled = distance_;
  out->position_std = position_std();
}

}  // namespace csb::estimator
