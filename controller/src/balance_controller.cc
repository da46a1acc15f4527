#include "csb/controller/balance_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>

#include <csb/geometry.h>
#include <csb/qp/grasp_map.h>

namespace csb::controller {
namespace {

using cassie_model::JointV;

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

qp::BalanceQpWeights ToQpWeights(const BalanceWeights& w) {
  qp::BalanceQpWeights q;
  for (int i = 0; i < 6; ++i) q.wrench[i] = w.wrench[i];
  q.hip_yaw_torque = w.hip_yaw_torque;
  q.quasi_static.setConstant(w.quasi_static);
  q.force_norm = w.force_norm;
  q.edge_regularisation = w.edge_regularisation;
  q.torque_regularisation = w.torque_regularisation;
  return q;
}

qp::ActiveSetQpOptions QpOptions(const QpSettings& s) {
  qp::ActiveSetQpOptions o;
  o.max_iterations = s.max_iterations;
  return o;
}

}  // namespace

BalanceController::BalanceController(const ControllerConfig& config, const cassie_model::CassieModel& model)
    : config_(config),
      model_(model),
      pelvis_rate_gain_(config.gains.dr),
      builder_(ToQpWeights(config.weights)),
      qp_input_(qp::BalanceQpInput::Defaults()),
      solver_(qp::kNumBalanceVariables, qp::kNumBalanceGeneralRows, QpOptions(config.qp)) {
  x_.setZero();
  for (int k = 0; k < kNumMotors; ++k) qp_input_.torque_limit[k] = config.torque_limit[k];
  qp_input_.friction_coefficient.fill(config.contact.friction_coefficient);
  qp_input_.normal_force_min.fill(config.contact.normal_force_min);
  qp_input_.normal_force_max.fill(config.contact.normal_force_max);
}

// Eq. 14: CoM force from the CoM error relative to the board, torque from the quaternion error of the pelvis.
void BalanceController::DesiredWrench(const BalanceState& state, const BalanceReference& ref, BalanceOutput* out) {
  Eigen::Vector3d feet = Eigen::Vector3d::Zero(), feet_velocity = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumContactPoints; ++i) {
    feet += kin_.contact_position[i] / kNumContactPoints;
    feet_velocity += kin_.contact_velocity[i] / kNumContactPoints;  // the board's velocity under the feet
  }
  const double c = std::cos(ref.board_heading), s = std::sin(ref.board_heading);
  const Eigen::Vector2d offset = config_.target.com_offset;
  const double h = config_.target.com_height;
  // Lean: the CoM tilts about the board axis by `lean`, keeping its distance h from the feet centre.
  const Eigen::Vector3d board_y(-s, c, 0.0);
  Eigen::Vector3d com_d = feet + Eigen::Vector3d(c * offset.x() - s * offset.y(), s * offset.x() + c * offset.y(), 0);
  com_d += h * (std::sin(ref.lean) * board_y + std::cos(ref.lean) * Eigen::Vector3d::UnitZ());
  // The gait's periodic sway: the CoM rides a smaller path than the feet, the centre of pressure stays central.
  com_d.head<2>() += ref.sway_offset;
  Eigen::Vector3d com_velocity_d = feet_velocity;
  com_velocity_d.head<2>() += ref.sway_velocity;
  Eigen::Vector3d com_acceleration_d = ref.com_acceleration;
  com_acceleration_d.head<2>() += ref.sway_acceleration;
  out->com = kin_.com;
  out->com_desired = com_d;

  const double m = model_.total_mass();
  const Eigen::Vector3d force = m * (com_acceleration_d - model_.gravity()) -
                                config_.gains.kp_com.cwiseProduct(kin_.com - com_d) -
                                config_.gains.kd_com.cwiseProduct(kin_.com_velocity - com_velocity_d);

  // Desired pelvis orientation: upright, yawed so that the rotor angle psi follows its reference.
  const Eigen::Matrix3d R = kin_.pelvis_rotation;
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double yaw_d = yaw - WrapAngle(state.psi - ref.psi);
  const Eigen::Matrix3d Rd = Eigen::AngleAxisd(yaw_d, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Quaterniond e(Rd.transpose() * R);  // (delta, xi): rotation from desired to actual
  const double delta = e.w() >= 0 ? e.w() : -e.w();
  const Eigen::Vector3d xi = e.w() >= 0 ? e.vec() : Eigen::Vector3d(-e.vec());
  const Eigen::Vector3d w_body = kin_.pelvis_angular_velocity_body;
  const Eigen::Vector3d w_d_body = R.transpose() * Eigen::Vector3d(0, 0, ref.board_heading_rate + ref.psi_rate);
  const Eigen::Vector3d kr_xi = config_.gains.kr.cwiseProduct(xi);
  const Eigen::Vector3d torque_body =
      -2.0 * (delta * kr_xi + Hat(xi) * kr_xi) - pelvis_rate_gain_.cwiseProduct(w_body - w_d_body);
  out->desired_wrench.head<3>() = force;
  out->desired_wrench.tail<3>() = R * torque_body;
}

// Contact Jacobian transpose and bias of the reduced model, with the tarsus coordinate eliminated: the achilles rod
// keeps knee + shin + tarsus nearly constant, so the rod carries the tarsus load into the knee (a motor) and the
// shin (the spring). Rows then read as the torques the motors must supply.
void BalanceController::ContactJacobianAndBias() {
  for (int i = 0; i < kNumContactPoints; ++i) jc_t_.middleCols<3>(3 * i) = kin_.contact_jacobian[i].transpose();
  bias_ = dyn_.bias;
  const Joint tarsus[2] = {kLeftTarsus, kRightTarsus}, knee[2] = {kLeftKnee, kRightKnee},
              shin[2] = {kLeftShin, kRightShin};
  for (int side = 0; side < 2; ++side) {
    const int t = JointV(tarsus[side]), k = JointV(knee[side]), sh = JointV(shin[side]);
    jc_t_.row(k) -= jc_t_.row(t);
    jc_t_.row(sh) -= jc_t_.row(t);
    bias_[k] -= bias_[t];
    bias_[sh] -= bias_[t];
  }
}

bool BalanceController::Compute(const BalanceState& state, const BalanceReference& ref, BalanceOutput* out) {
  cassie_model::UpdateKinematics(model_, state.q, state.v, &kin_);
  cassie_model::ComputeBiasForces(model_, kin_, &dyn_);
  DesiredWrench(state, ref, out);
  ContactJacobianAndBias();

  qp_input_.grasp_map = qp::GraspMap(kin_.contact_position, kin_.com);
  qp_input_.desired_wrench = out->desired_wrench;
  qp_input_.contact_jacobian_transpose = qp::BalanceQpBuilder::ActuatedRows(jc_t_);
  const Joint hip_yaw[2] = {kLeftHipYaw, kRightHipYaw};
  for (int side = 0; side < 2; ++side) {
    const int iq = cassie_model::JointQ(hip_yaw[side]), iv = JointV(hip_yaw[side]);
    qp_input_.desired_hip_yaw_torque[side] = config_.gains.kp_hip_yaw * (ref.hip_yaw[side] - state.q[iq]) +
                                            config_.gains.kd_hip_yaw * (ref.hip_yaw_rate[side] - state.v[iv]);
  }
  // The legs' own gravity and bias forces, which the motors hold beside the contact forces.
  for (int k = 0; k < kNumMotors; ++k) qp_input_.quasi_static_offset[k] = bias_[kNumFloatingBaseDofs + kMotorJoint[k]];
  builder_.Build(qp_input_, &qp_);

  const auto solve_start = std::chrono::steady_clock::now();
  const qp::QpStatus status =
      solver_.Solve(qp_.hessian, qp_.gradient, qp_.rows, qp_.row_lower, qp_.row_upper, qp_.lower, qp_.upper, x_);
  out->qp_solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - solve_start).count();
  out->qp_iterations = solver_.iterations();
  out->qp_status = status;
  // The iteration bound leaves the documented fallback in x_, which is used; any other failure leaves x_ untouched.
  if (status != qp::QpStatus::kSolved && status != qp::QpStatus::kIterationLimit) {
    solver_.ResetWarmStart();
    out->torque = last_torque_;
    return false;
  }

  const qp::ContactForceVector f = qp_.edges * x_.head<qp::kNumEdgeWeights>();
  out->solved_wrench = qp_input_.grasp_map * f;
  for (int i = 0; i < kNumContactPoints; ++i) {
    out->contact_force[i] = f.segment<3>(3 * i);
    out->normal_force[i] = f[3 * i + 2];
    out->friction_ratio[i] = f.segment<2>(3 * i).norm() / std::max(f[3 * i + 2], 1e-9);
  }
  for (int k = 0; k < kNumMotors; ++k) {
    const int dof = JointV(kMotorJoint[k]);
    const double damping = config_.gains.joint_damping[k % kMotorsPerLeg] * state.v[dof];
    out->torque[k] = std::clamp(x_[qp::kNumEdgeWeights + k] - damping, -config_.torque_limit[k],
                                config_.torque_limit[k]);
  }
  last_torque_ = out->torque;
  return true;
}

}  // namespace csb::controller
