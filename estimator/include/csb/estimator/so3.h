// Small rotation helpers of the filters (header-only, allocation-free).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include <csb/geometry.h>

namespace csb::estimator {

using csb::Skew;
using csb::WrapAngle;

// Rotation matrix of the rotation vector w (Rodrigues), exact to round-off near zero.
inline Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  const Eigen::Matrix3d k = Skew(w);
  if (angle < 1e-8) return Eigen::Matrix3d::Identity() + k + 0.5 * k * k;
  return Eigen::Matrix3d::Identity() + (std::sin(angle) / angle) * k +
         ((1.0 - std::cos(angle)) / (angle * angle)) * k * k;
}

// Heading of the body x axis projected on the world xy plane (Z-Y-X yaw).
inline double YawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

// Rotation matrix about z.
inline Eigen::Matrix2d Rot2(double angle) {
  Eigen::Matrix2d r;
  const double c = std::cos(angle), s = std::sin(angle);
  r << c, -s, s, c;
  return r;
}

}  // namespace csb::estimator
