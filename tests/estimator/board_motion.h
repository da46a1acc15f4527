// Exact snakeboard motion at fixed pad angles and the sensor readings it produces, for the board filter tests.
#pragma once

#include <cmath>

#include "csb/estimator/estimator_config.h"
#include "csb/estimator/samples.h"

namespace csb::estimator::test_support {

// The shipped config's board: the sensor readings below are those of the board the filter believes in.
inline BoardGeometry TestBoardGeometry() { return LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH).board; }

// Rigid planar motion with both no-slip constraints met: given the board-frame forward speed u of the centre,
// w = u (tan phi_f + tan phi_b) / 2 and omega = u (tan phi_f - tan phi_b) / (2 l).
struct SteadyBoardMotion {
  BoardGeometry geometry;
  double u = 0.0, phi_b = 0.0, phi_f = 0.0;
  double x0 = 0.0, y0 = 0.0, theta0 = 0.0;

  double w() const { return u * (std::tan(phi_f) + std::tan(phi_b)) / 2.0; }
  double omega() const { return u * (std::tan(phi_f) - std::tan(phi_b)) / (2.0 * geometry.half_length); }

  // Pose at time t (closed form of the constant body-velocity motion).
  Eigen::Vector3d Pose(double t) const {
    const double om = omega(), th = theta0 + om * t;
    double dx, dy;  // displacement in the initial board frame
    if (std::abs(om) < 1e-12) {
      dx = u * t;
      dy = w() * t;
    } else {
      dx = (u * std::sin(om * t) + w() * (std::cos(om * t) - 1.0)) / om;
      dy = (u * (1.0 - std::cos(om * t)) + w() * std::sin(om * t)) / om;
    }
    const double c = std::cos(theta0), s = std::sin(theta0);
    return Eigen::Vector3d(x0 + c * dx - s * dy, y0 + s * dx + c * dy, th);
  }

  BoardSample Sample(double t, int64_t seq, double gyro_bias = 0.0) const {
    BoardSample s;
    s.utime = static_cast<int64_t>(std::llround(t * 1e6));
    s.seq = seq;
    s.pad_angle_back = phi_b;
    s.pad_angle_front = phi_f;
    const double l = geometry.half_length, half_track = geometry.wheel_track / 2.0, r = geometry.wheel_radius;
    const double axle_back = u / std::cos(phi_b), axle_front = u / std::cos(phi_f);
    s.wheel_speed << (axle_back - half_track * omega()) / r, (axle_back + half_track * omega()) / r,
        (axle_front - half_track * omega()) / r, (axle_front + half_track * omega()) / r;
    (void)l;
    s.gyro << 0.0, 0.0, omega() + gyro_bias;
    return s;
  }
};

}  // namespace csb::estimator::test_support
