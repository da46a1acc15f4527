#include "csb/controller/lcm_adapters.h"

namespace csb::controller {

void FromMessage(const robot_state_t& msg, BalanceState* out) {
  using namespace cassie_model;
  for (int i = 0; i < 3; ++i) {
    out->q[kPelvisPositionQ + i] = msg.pelvis_position[i];
    out->v[kPelvisLinearVelocityV + i] = msg.pelvis_velocity[i];
    out->v[kPelvisAngularVelocityV + i] = msg.pelvis_angular_velocity[i];
  }
  for (int i = 0; i < 4; ++i) out->q[kPelvisQuaternionQ + i] = msg.pelvis_orientation[i];
  for (int j = 0; j < kNumLegJoints; ++j) {
    out->q[JointQ(static_cast<Joint>(j))] = msg.joint_position[j];
    out->v[JointV(static_cast<Joint>(j))] = msg.joint_velocity[j];
  }
}

void FromMessage(const board_state_t& msg, BoardState* out) {
  // In BoardState's order: position, heading, rotor and pads, their rates, speed.
  *out = BoardState{msg.x,  msg.y,  msg.theta,  msg.psi,  msg.phi_b, msg.phi_f,
                    msg.xd, msg.yd, msg.thetad, msg.psid, msg.speed};
}

void FromMessage(const operator_command_t& msg, RideCommand* out) {
  out->ride = msg.mode == operator_command_t::MODE_RIDE;
  out->speed_loop = msg.speed_loop;
  out->lateral_loop = msg.lateral_loop;
  out->heading_loop = msg.heading_loop;
  out->lean = msg.lean;
  out->desired_speed = msg.desired_speed;
  out->desired_heading = msg.desired_heading;
  out->desired_heading_rate = msg.desired_heading_rate;
  out->desired_lateral = msg.desired_lateral;
}

PathPoints PathOf(const operator_command_t& msg) {
  PathPoints path;
  path.x = msg.path_x.data();
  path.y = msg.path_y.data();
  path.count = msg.num_path_points;
  path.closed = msg.path_closed;
  return path;
}

void ToTorqueCommand(const std::array<double, kNumMotors>& torque, double damping_gain, motor_command_t* out) {
  out->mode = motor_command_t::MODE_TORQUE;
  for (int k = 0; k < kNumMotors; ++k) {
    out->torque[k] = torque[k];
    out->damping[k] = damping_gain;
  }
}

void ToDampingCommand(double damping_gain, motor_command_t* out) {
  out->mode = motor_command_t::MODE_DAMPING;
  for (int k = 0; k < kNumMotors; ++k) {
    out->torque[k] = 0.0;
    out->damping[k] = damping_gain;
  }
}

int8_t DebugQpStatus(qp::QpStatus status) {
  switch (status) {
    case qp::QpStatus::kSolved: return 0;
    case qp::QpStatus::kIterationLimit: return 1;
    default: return 2;
  }
}

void ToDebugMessage(const BalanceOutput& balance, const RideDebug& ride, controller_debug_t* out) {
  for (int i = 0; i < 6; ++i) {
    out->desired_wrench[i] = balance.desired_wrench[i];
    out->solved_wrench[i] = balance.solved_wrench[i];
  }
  for (int i = 0; i < kNumContactPoints; ++i) {
    for (int k = 0; k < 3; ++k) out->contact_force[3 * i + k] = balance.contact_force[i][k];
    out->friction_ratio[i] = balance.friction_ratio[i];
    out->normal_force[i] = balance.normal_force[i];
  }
  for (int k = 0; k < 3; ++k) {
    out->com_position[k] = balance.com[k];
    out->com_desired[k] = balance.com_desired[k];
  }
  out->gait_phase = ride.phase;
  out->gait_amplitude = ride.amplitude;
  out->gait_offset = ride.offset;
  out->lean_angle = ride.lean;
  out->turn_curvature = ride.curvature;
  out->gait_rotor_amplitude = ride.rotor_amplitude;
  out->gait_pad_amplitude = ride.pad_amplitude;
  out->gait_frequency = ride.frequency;
  out->qp_iterations = balance.qp_iterations;
  out->qp_status = DebugQpStatus(balance.qp_status);
  out->qp_solve_time_us = balance.qp_solve_time_us;
}

}  // namespace csb::controller
