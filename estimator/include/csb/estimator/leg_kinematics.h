// What the estimator needs from a Cassie leg model, behind an interface so the filters can be tested with
// synthetic kinematics. The production implementation wraps csb_cassie_model (cassie_leg_kinematics.h).
#pragma once

#include <csb/eigen_init.h>
#include <Eigen/Core>
#include <array>

#include "csb/estimator/samples.h"

namespace csb::estimator {

// Joint state in the 14 reduced coordinates, from the raw motor and joint encoders.
struct LegJointState {
  JointVector position = JointVector::Zero();
  JointVector velocity = JointVector::Zero();
  SpringVector spring_deflection = SpringVector::Zero();  // L shin, L heel, R shin, R heel
};

// The four foot contact points (kContactPoint* order) in the pelvis frame and their Jacobians with respect to the
// 14 leg joints: d(position)/dt = jacobian * joint velocity (pelvis fixed).
struct ContactKinematics {
  std::array<Eigen::Vector3d, kNumContactPoints> position = csb::ZeroArray<Eigen::Vector3d, kNumContactPoints>();
  std::array<Eigen::Matrix<double, 3, kNumLegJoints>, kNumContactPoints> jacobian =
      csb::ZeroArray<Eigen::Matrix<double, 3, kNumLegJoints>, kNumContactPoints>();
};

class LegKinematics {
 public:
  virtual ~LegKinematics() = default;
  // Raw encoders to reduced coordinates and spring deflections. Must not allocate.
  virtual void MapJoints(const RobotSample& sample, LegJointState* out) const = 0;
  // Contact points and Jacobians at the given joint positions. Must not allocate.
  virtual void Evaluate(const JointVector& joint_position, ContactKinematics* out) const = 0;
};

}  // namespace csb::estimator
