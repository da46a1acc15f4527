#include "csb/qp/balance_qp_builder.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "balance_qp_instances.h"

namespace csb::qp {
namespace {

using Variables = Eigen::Matrix<double, kNumBalanceVariables, 1>;

// The cost of eq. 15 evaluated term by term from the forces and torques.
double PhysicsCost(const BalanceQpInput& in, const BalanceQpWeights& w, const ContactForceVector& f,
                   const MotorVector& tau, const Eigen::Matrix<double, kNumEdgeWeights, 1>& rho) {
  const Vector6 wrench_error = in.grasp_map * f - in.desired_wrench;
  const Eigen::Vector2d hip_error(tau[kLeftHipYawMotor] - in.desired_hip_yaw_torque[0],
                                  tau[kRightHipYawMotor] - in.desired_hip_yaw_torque[1]);
  const MotorVector consistency = tau + in.contact_jacobian_transpose * f - in.quasi_static_offset;
  return wrench_error.dot(w.wrench.asDiagonal() * wrench_error) + w.hip_yaw_torque * hip_error.squaredNorm() +
         consistency.dot(w.quasi_static.asDiagonal() * consistency) + w.force_norm * f.squaredNorm() +
         w.edge_regularisation * rho.squaredNorm() + w.torque_regularisation * tau.squaredNorm();
}

TEST(BalanceQpBuilder, QuadraticEqualsThePhysicsCostAtRandomPoints) {
  std::mt19937 rng(1);
  const BalanceQpWeights w = testing::TeachingWeights();
  const BalanceQpBuilder builder(w);
  BalanceQp qp;
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int trial = 0; trial < 200; ++trial) {
    const BalanceQpInput in = testing::RandomBalanceInput(&rng);
    builder.Build(in, &qp);
    Variables x;
    for (int k = 0; k < kNumBalanceVariables; ++k) x[k] = u(rng) - (k < kNumEdgeWeights ? 0.0 : 50.0);
    const double quadratic = 0.5 * x.dot(qp.hessian * x) + qp.gradient.dot(x) + qp.constant;
    const double physics = PhysicsCost(in, w, BalanceQpBuilder::ContactForces(qp, x), BalanceQpBuilder::MotorTorques(x),
                                       x.head<kNumEdgeWeights>());
    EXPECT_NEAR(quadratic, physics, 1e-9 * physics) << "trial " << trial;
  }
}

TEST(BalanceQpBuilder, HessianIsSymmetricPositiveDefinite) {
  std::mt19937 rng(2);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  BalanceQp qp;
  builder.Build(testing::RandomBalanceInput(&rng), &qp);
  EXPECT_NEAR((qp.hessian - qp.hessian.transpose()).lpNorm<Eigen::Infinity>(), 0.0, 1e-9);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(qp.hessian);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

TEST(BalanceQpBuilder, EdgesLieOnTheFrictionConeOfTheirContact) {
  std::mt19937 rng(3);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  const BalanceQpInput in = testing::RandomBalanceInput(&rng);
  BalanceQp qp;
  builder.Build(in, &qp);
  for (int i = 0; i < kNumContactPoints; ++i) {
    const Eigen::Vector3d normal = in.contact_rotation[i].col(2);
    for (int j = 0; j < kEdgesPerContact; ++j) {
      const Eigen::Vector3d v = qp.edges.block<3, 1>(3 * i, kEdgesPerContact * i + j);
      const double along = v.dot(normal);
      EXPECT_NEAR(along, 1.0, 1e-12);
      EXPECT_NEAR((v - along * normal).norm(), in.friction_coefficient[i] * along, 1e-12);
    }
    // Edges of other contacts do not act here.
    const double all = qp.edges.middleRows<3>(3 * i).cwiseAbs().sum();
    const double own = qp.edges.block<3, kEdgesPerContact>(3 * i, kEdgesPerContact * i).cwiseAbs().sum();
    EXPECT_EQ(all, own);
  }
}

TEST(BalanceQpBuilder, BoundsAndRowsFollowContactsAndLimits) {
  BalanceQpInput in = BalanceQpInput::Defaults();
  in.in_contact[kRightHeelPoint] = false;
  in.normal_force_min[kLeftToePoint] = 15.0;
  in.normal_force_max[kLeftToePoint] = 120.0;
  const BalanceQpBuilder builder(testing::TeachingWeights());
  BalanceQp qp;
  builder.Build(in, &qp);
  EXPECT_EQ(qp.lower.head<kNumEdgeWeights>().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(qp.upper.segment<kEdgesPerContact>(kEdgesPerContact * kRightHeelPoint).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(std::isinf(qp.upper[kEdgesPerContact * kLeftHeelPoint]));
  EXPECT_EQ(qp.row_lower[kLeftToePoint], 15.0);
  EXPECT_EQ(qp.row_upper[kLeftToePoint], 120.0);
  EXPECT_EQ(qp.rows.row(kLeftToePoint).sum(), kEdgesPerContact);
  for (int k = 0; k < kNumMotors; ++k) {
    EXPECT_EQ(qp.upper[kNumEdgeWeights + k], kMotorTorqueLimit[k]);
    EXPECT_EQ(qp.lower[kNumEdgeWeights + k], -kMotorTorqueLimit[k]);
  }
}

TEST(BalanceQpBuilder, ActuatedRowsPickTheMotorJoints) {
  FullContactJacobianTranspose full;
  for (int dof = 0; dof < kNumReducedDofs; ++dof) full.row(dof).setConstant(dof);
  const ContactJacobianTranspose actuated = BalanceQpBuilder::ActuatedRows(full);
  EXPECT_EQ(actuated(kLeftHipRollMotor, 0), kNumFloatingBaseDofs + kLeftHipRoll);
  EXPECT_EQ(actuated(kLeftFootMotor, 5), kNumFloatingBaseDofs + kLeftToe);
  EXPECT_EQ(actuated(kRightKneeMotor, 11), kNumFloatingBaseDofs + kRightKnee);
  EXPECT_EQ(actuated(kRightFootMotor, 3), kNumFloatingBaseDofs + kRightToe);
}

TEST(BalanceQpBuilder, RejectsBadWeights) {
  BalanceQpWeights w = testing::TeachingWeights();
  w.edge_regularisation = 0.0;
  EXPECT_THROW(BalanceQpBuilder{w}, std::invalid_argument);
  w = testing::TeachingWeights();
  w.wrench[2] = -1.0;
  EXPECT_THROW(BalanceQpBuilder{w}, std::invalid_argument);
  w = testing::TeachingWeights();
  w.quasi_static[4] = std::nan("");
  EXPECT_THROW(BalanceQpBuilder{w}, std::invalid_argument);
}

}  // namespace
}  // namespace csb::qp
