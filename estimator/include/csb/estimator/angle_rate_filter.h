// Two-state Kalman filter (angle, rate) on a constant-rate model, for the pad encoders.
#pragma once

#include <Eigen/Core>

namespace csb::estimator {

class AngleRateFilter {
 public:
  AngleRateFilter(double measurement_std, double acceleration_std);
  void Reset(double angle);
  // Advances by dt seconds (dt > 0) and fuses one angle reading.
  void Update(double dt, double measured_angle);
  double angle() const { return x_[0]; }
  double rate() const { return x_[1]; }
  double rate_variance() const { return p_(1, 1); }

 private:
  double measurement_variance_ = 0;
  double acceleration_variance_ = 0;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Identity();
};

}  // namespace csb::estimator
