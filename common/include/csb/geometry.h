// Small geometry shared by every process, written once: the skew matrix of the cross product, the one angle
// wrapping convention of the stack and the gravity constant. Header-only and allocation-free (real-time safe).
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace csb {

// Standard gravity as the models use it (m/s^2, magnitude): MuJoCo's default opt.gravity is (0, 0, -kGravity),
// the reduced model and the snakeboard dynamics take the same value.
inline constexpr double kGravity = 9.81;

// The matrix S(v) with S(v) w = v x w.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The angle a wrapped to (-pi, pi]: both +pi and -pi give +pi, so every heading has exactly one value and a
// difference of two headings is the shorter way round. Exact for |a| up to any finite value (std::remainder is
// exact); NaN stays NaN.
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace csb
