// Leg kinematics with a known answer for the filter tests: each contact point moves linearly with the joints,
// position_i = base_i + A_i q, so its Jacobian is exactly A_i. Raw-to-reduced mapping: motors drive the joints of
// kMotorJoint, the encoders give shin and tarsus, the shin spring deflection is the shin angle and the heel spring
// deflection is the foot encoder (a stand-in with the same role).
#pragma once

#include <csb/eigen_init.h>
#include <array>

#include "csb/estimator/leg_kinematics.h"

namespace csb::estimator::test_support {

class SyntheticLegKinematics : public LegKinematics {
 public:
  // Feet 0.27 m apart along the pelvis y axis, 0.9 m below the pelvis, toe 5 cm ahead of the heel.
  SyntheticLegKinematics() {
    base_[kLeftToePoint] = Eigen::Vector3d(0.05, 0.135, -0.9);
    base_[kLeftHeelPoint] = Eigen::Vector3d(-0.05, 0.135, -0.9);
    base_[kRightToePoint] = Eigen::Vector3d(0.05, -0.135, -0.9);
    base_[kRightHeelPoint] = Eigen::Vector3d(-0.05, -0.135, -0.9);
    for (int i = 0; i < kNumContactPoints; ++i) {
      gain_[i].setZero();
      const int first = i < 2 ? 0 : kJointsPerLeg;  // a point moves with its own leg's joints only
      for (int j = 0; j < kJointsPerLeg; ++j) {
        gain_[i](j % 3, first + j) = 0.1 * (1 + j % 2);
      }
    }
  }

  void MapJoints(const RobotSample& s, LegJointState* out) const override {
    for (int m = 0; m < kNumMotors; ++m) {
      out->position[kMotorJoint[m]] = s.motor_position[m];
      out->velocity[kMotorJoint[m]] = s.motor_velocity[m];
    }
    const Joint encoder_joint[kNumEncoders] = {kLeftShin, kLeftTarsus, kLeftToe, kRightShin, kRightTarsus, kRightToe};
    for (int e = 0; e < kNumEncoders; ++e) {
      if (encoder_joint[e] == kLeftToe || encoder_joint[e] == kRightToe) continue;  // toes come from the motors
      out->position[encoder_joint[e]] = s.encoder_position[e];
      out->velocity[encoder_joint[e]] = s.encoder_velocity[e];
    }
    out->spring_deflection << s.encoder_position[kLeftShinEncoder], s.encoder_position[kLeftFootEncoder],
        s.encoder_position[kRightShinEncoder], s.encoder_position[kRightFootEncoder];
  }

  void Evaluate(const JointVector& q, ContactKinematics* out) const override {
    for (int i = 0; i < kNumContactPoints; ++i) {
      out->position[i] = base_[i] + gain_[i] * q;
      out->jacobian[i] = gain_[i];
    }
  }

  Eigen::Vector3d Point(int i, const JointVector& q) const { return base_[i] + gain_[i] * q; }

 private:
  std::array<Eigen::Vector3d, kNumContactPoints> base_ = csb::ZeroArray<Eigen::Vector3d, kNumContactPoints>();
  std::array<Eigen::Matrix<double, 3, kNumLegJoints>, kNumContactPoints> gain_ =
      csb::ZeroArray<Eigen::Matrix<double, 3, kNumLegJoints>, kNumContactPoints>();
};

}  // namespace csb::estimator::test_support
