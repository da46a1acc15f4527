// Spatial-vector helpers (Featherstone notation), world frame about the world origin, [angular; linear].
#pragma once

#include <csb/geometry.h>

#include "csb/cassie_model/cassie_types.h"

namespace csb::cassie_model::spatial {

using csb::Skew;

// Motion subspace of a revolute joint with world axis `axis` through world point `anchor`.
inline Vector6d RevoluteAxis(const Eigen::Vector3d& axis, const Eigen::Vector3d& anchor) {
  Vector6d s;
  s << axis, anchor.cross(axis);
  return s;
}

// Motion cross product: the rate of change of motion vector m carried by a body moving with v.
inline Vector6d CrossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out << v.head<3>().cross(m.head<3>()), v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

// Force cross product: the rate of change of force vector f carried by a body moving with v.
inline Vector6d CrossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out << v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>()), v.head<3>().cross(f.tail<3>());
  return out;
}

// Spatial inertia about the world origin of a body of `mass`, world CoM `com`, world inertia about the CoM.
inline Matrix6d SpatialInertia(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_about_com) {
  const Eigen::Matrix3d c = Skew(com);
  Matrix6d out;
  out.topLeftCorner<3, 3>() = inertia_about_com - mass * c * c;
  out.topRightCorner<3, 3>() = mass * c;
  out.bottomLeftCorner<3, 3>() = -mass * c;
  out.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  return out;
}

}  // namespace csb::cassie_model::spatial
