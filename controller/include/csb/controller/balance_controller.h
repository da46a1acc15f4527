// The force-balance law (Ott, Roa, Hirzinger 2011; paper eqs. 14-16) for Cassie standing on the snakeboard:
// a desired CoM wrench from the CoM and pelvis-orientation errors, distributed over the four foot contact points
// by the balance QP inside linearised friction cones and torque limits, with hip-yaw torque tracking and the
// quasi-static torque consistency (gravity of the legs included). The CoM target is relative to the board.
// Constructed once; Compute does not allocate.
#pragma once

#include <csb/eigen_init.h>
#include <array>

#include <Eigen/Core>

#include <csb/cassie_model/cassie_dynamics.h>
#include <csb/cassie_model/cassie_kinematics.h>
#include <csb/cassie_model/cassie_model.h>
#include <csb/qp/active_set_qp.h>
#include <csb/qp/balance_qp_builder.h>

#include "csb/controller/balance_state.h"
#include "csb/controller/controller_config.h"

namespace csb::controller {

// What the outer loops (gaits, speed, heading, lean) ask of the balance law this tick.
struct BalanceReference {
  double board_heading = 0.0;          // theta_s, world yaw of the board axis
  double board_heading_rate = 0.0;
  double psi = 0.0;                    // desired rotor angle: pelvis yaw relative to the board, from the nominal
  double psi_rate = 0.0;
  Eigen::Vector2d hip_yaw{0, 0};       // desired hip-yaw angles, left, right (drive gait)
  Eigen::Vector2d hip_yaw_rate{0, 0};
  double lean = 0.0;                   // rad, CoM tilt about the board axis, positive to the board's +y side
  Eigen::Vector3d com_acceleration{0, 0, 0};  // feedforward: the board's acceleration under the feet, world
  // The drive gait's sway ridden out (gait_sway.h): moves the CoM reference off the feet's centre, world.
  Eigen::Vector2d sway_offset{0, 0}, sway_velocity{0, 0}, sway_acceleration{0, 0};
};

struct BalanceOutput {
  std::array<double, kNumMotors> torque{};
  Eigen::Matrix<double, 6, 1> desired_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> solved_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  std::array<Eigen::Vector3d, kNumContactPoints> contact_force = csb::ZeroArray<Eigen::Vector3d, kNumContactPoints>();
  std::array<double, kNumContactPoints> friction_ratio{}, normal_force{};
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_desired = Eigen::Vector3d::Zero();
  int qp_iterations = 0;
  // kSolved; kIterationLimit: the solver's fallback solution is used; any other: the previous torques are reused.
  qp::QpStatus qp_status = qp::QpStatus::kSolved;
  double qp_solve_time_us = 0.0;  // wall time of the QP solve alone (the active-set iterations)
};

class BalanceController {
 public:
  BalanceController(const ControllerConfig& config, const cassie_model::CassieModel& model);

  // Returns false when the solve failed and the previous torques were reused.
  bool Compute(const BalanceState& state, const BalanceReference& ref, BalanceOutput* out);

  // The pelvis rate gain in use (config.gains.dr until set): the delay compensation lowers it for a longer
  // prediction horizon (RateGainScale).
  void SetPelvisRateGain(const Eigen::Vector3d& dr) { pelvis_rate_gain_ = dr; }
  const Eigen::Vector3d& pelvis_rate_gain() const { return pelvis_rate_gain_; }

  const cassie_model::CassieKinematics& kinematics() const { return kin_; }
  double total_mass() const { return model_.total_mass(); }

 private:
  void DesiredWrench(const BalanceState& state, const BalanceReference& ref, BalanceOutput* out);
  void ContactJacobianAndBias();

  const ControllerConfig config_;
  const cassie_model::CassieModel& model_;
  Eigen::Vector3d pelvis_rate_gain_ = Eigen::Vector3d::Zero();
  cassie_model::CassieKinematics kin_;
  cassie_model::CassieDynamics dyn_;
  qp::BalanceQpBuilder builder_;
  qp::BalanceQpInput qp_input_;
  qp::BalanceQp qp_;
  qp::ActiveSetQp solver_;
  qp::BalanceQp::VariableVector x_ = qp::BalanceQp::VariableVector::Zero();
  // With the tarsus folded into knee and shin (achilles rod).
  qp::FullContactJacobianTranspose jc_t_ = qp::FullContactJacobianTranspose::Zero();
  Eigen::Matrix<double, kNumReducedDofs, 1> bias_ = Eigen::Matrix<double, kNumReducedDofs, 1>::Zero();  // likewise
  std::array<double, kNumMotors> last_torque_{};
};

}  // namespace csb::controller
