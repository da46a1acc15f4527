// Builds the balance QP of the force-balance controller (paper eq. 15) from the physics of one control tick,
// in the form solved by ActiveSetQp. Formulation, units and conventions: controller/qp/README.md.
//
// Variables x = [rho (16); tau (10)]: rho_ij >= 0 weighs edge j of the friction pyramid of contact point i
// (contact-point order of csb/cassie_joints.h, 4 edges each), so the contact force is f_i = sum_j rho_ij v_ij
// and the friction cone becomes a bound; tau are the motor torques in motor order, bounded by the limits.
// General rows: the normal force of each contact, sum_j rho_ij, between normal_force_min and normal_force_max.
#pragma once

#include <csb/eigen_init.h>
#include <Eigen/Core>
#include <array>

#include "csb/cassie_joints.h"

namespace csb::qp {

inline constexpr int kEdgesPerContact = 4;
inline constexpr int kNumContactForces = 3 * kNumContactPoints;                 // 12
inline constexpr int kNumEdgeWeights = kEdgesPerContact * kNumContactPoints;    // 16
inline constexpr int kNumBalanceVariables = kNumEdgeWeights + kNumMotors;       // 26
inline constexpr int kNumBalanceGeneralRows = kNumContactPoints;                // 4

using Vector6 = Eigen::Matrix<double, 6, 1>;
using MotorVector = Eigen::Matrix<double, kNumMotors, 1>;
using ContactForceVector = Eigen::Matrix<double, kNumContactForces, 1>;
using ContactJacobianTranspose = Eigen::Matrix<double, kNumMotors, kNumContactForces>;         // actuated rows
using FullContactJacobianTranspose = Eigen::Matrix<double, kNumReducedDofs, kNumContactForces>;  // all 20 dofs

// Cost weights; they are configuration, checked once by the BalanceQpBuilder constructor.
struct BalanceQpWeights {
  Vector6 wrench = Vector6::Zero();  // W_F: diagonal on the CoM wrench error, force rows (1/N^2) then torque rows
  double hip_yaw_torque = 0.0;       // W_tau on the two hip-yaw torque errors (1/(N m)^2)
  MotorVector quasi_static = MotorVector::Zero();  // W_delta: diagonal on tau + Jc^T f, motor order (1/(N m)^2)
  double force_norm = 0.0;             // on |f|^2 over all contacts: spreads the load (1/N^2)
  double edge_regularisation = 0.0;    // on |rho|^2, > 0: makes the QP strictly convex (rho has 4 more entries than f)
  double torque_regularisation = 0.0;  // on |tau|^2, >= 0
};

// The physics of one tick. All forces are the ground's forces on the robot, world frame.
struct BalanceQpInput {
  using WrenchMap = Eigen::Matrix<double, 6, kNumContactForces>;
  WrenchMap grasp_map = WrenchMap::Zero();   // G: contact forces -> wrench about the CoM
  Vector6 desired_wrench = Vector6::Zero();     // F_com of eq. 14: force (N) then torque (N m)
  // Jc^T, the 10 actuated rows in motor order.
  ContactJacobianTranspose contact_jacobian_transpose = ContactJacobianTranspose::Zero();
  Eigen::Vector2d desired_hip_yaw_torque = Eigen::Vector2d::Zero();  // eq. 16: left, right hip yaw (N m)
  // h in the consistency term |tau + Jc^T f - h|^2: the motor torques that hold the legs themselves (gravity
  // and bias forces of the leg dofs, motor order, N m); 0 gives the paper's |tau + Jc^T f|^2.
  MotorVector quasi_static_offset = MotorVector::Zero();
  MotorVector torque_limit = MotorVector::Zero();                // |tau_k| <= torque_limit_k (N m)
  std::array<double, kNumContactPoints> friction_coefficient{};  // mu per contact point
  // Rotation from the contact frame (z along the contact normal) to the world frame, per contact point.
  std::array<Eigen::Matrix3d, kNumContactPoints> contact_rotation =
      csb::IdentityArray<Eigen::Matrix3d, kNumContactPoints>();
  // A contact that is not in contact carries no force: its edge weights are bounded to 0.
  std::array<bool, kNumContactPoints> in_contact{};
  std::array<double, kNumContactPoints> normal_force_min{};  // N, >= 0 keeps the contact loaded
  std::array<double, kNumContactPoints> normal_force_max{};  // N, +inf when unbounded

  // Flat contacts (identity rotations), all in contact, motor limits of csb/cassie_joints.h, mu = 0.8,
  // normal force in [0, inf), no quasi-static offset; the caller fills grasp_map, desired_wrench, the Jacobian and the hip torques.
  static BalanceQpInput Defaults();
};

// The QP in ActiveSetQp form: min 1/2 x^T H x + g^T x, lower <= x <= upper, row_lower <= A x <= row_upper.
struct BalanceQp {
  using Hessian = Eigen::Matrix<double, kNumBalanceVariables, kNumBalanceVariables>;
  using VariableVector = Eigen::Matrix<double, kNumBalanceVariables, 1>;
  using RowMatrix = Eigen::Matrix<double, kNumBalanceGeneralRows, kNumBalanceVariables>;
  using RowVector = Eigen::Matrix<double, kNumBalanceGeneralRows, 1>;
  using EdgeMatrix = Eigen::Matrix<double, kNumContactForces, kNumEdgeWeights>;
  Hessian hessian = Hessian::Zero();
  VariableVector gradient = VariableVector::Zero();
  RowMatrix rows = RowMatrix::Zero();
  RowVector row_lower = RowVector::Zero();
  RowVector row_upper = RowVector::Zero();
  VariableVector lower = VariableVector::Zero();
  VariableVector upper = VariableVector::Zero();
  // Constant dropped from the cost: cost = 1/2 x^T H x + g^T x + constant is the weighted residual of eq. 15.
  double constant = 0.0;
  // Edge directions, column 4 i + j is v_ij (world frame): f = edges * rho.
  EdgeMatrix edges = EdgeMatrix::Zero();
};

class BalanceQpBuilder {
 public:
  // Throws std::invalid_argument on negative or non-finite weights or edge_regularisation <= 0.
  explicit BalanceQpBuilder(const BalanceQpWeights& weights);

  // Fills *qp without allocating. Non-finite input passes through: the solver rejects it with kInvalidInput.
  void Build(const BalanceQpInput& input, BalanceQp* qp) const;

  // The physical quantities of a solution x.
  static ContactForceVector ContactForces(const BalanceQp& qp, const Eigen::Ref<const Eigen::VectorXd>& x);
  static MotorVector MotorTorques(const Eigen::Ref<const Eigen::VectorXd>& x);

  // The 10 actuated rows (motor order) of a contact Jacobian transpose over the 20 dofs of the reduced model
  // (6 floating-base dofs, then the 14 leg joints of csb/cassie_joints.h).
  static ContactJacobianTranspose ActuatedRows(const FullContactJacobianTranspose& full);

  const BalanceQpWeights& weights() const { return weights_; }

 private:
  BalanceQpWeights weights_;
};

}  // namespace csb::qp
