#include "csb/estimator/lcm_adapters.h"

#include <cmath>

namespace csb::estimator {
namespace {

template <int N>
void CopyIn(const double (&from)[N], Eigen::Matrix<double, N, 1>* to) {
  for (int i = 0; i < N; ++i) (*to)[i] = from[i];
}

template <typename Vector, int N>
void CopyOut(const Vector& from, double (&to)[N]) {
  for (int i = 0; i < N; ++i) to[i] = from[i];
}

template <int N>
bool Finite(const double (&values)[N]) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

bool TruthIsWellFormed(const ground_truth_t& t) {
  if (t.nq < 0 || t.nv < 0 || static_cast<size_t>(t.nq) != t.qpos.size() ||
      static_cast<size_t>(t.nv) != t.qvel.size()) {
    return false;
  }
  return Finite(t.pelvis_position) && Finite(t.pelvis_orientation) && Finite(t.pelvis_velocity) &&
         Finite(t.pelvis_angular_velocity) && Finite(t.joint_position) && Finite(t.joint_velocity) &&
         Finite(t.spring_deflection) && Finite(t.board_planar) && Finite(t.board_planar_rate);
}

}  // namespace

void FromMessage(const robot_output_t& m, RobotSample* out) {
  out->utime = m.utime;
  out->seq = m.seq;
  CopyIn(m.motor_position, &out->motor_position);
  CopyIn(m.motor_velocity, &out->motor_velocity);
  CopyIn(m.joint_position, &out->encoder_position);
  CopyIn(m.joint_velocity, &out->encoder_velocity);
  out->imu_good = m.imu_data_good;
  out->imu_orientation_wxyz = Eigen::Vector4d(m.imu_orientation[0], m.imu_orientation[1], m.imu_orientation[2],
                                              m.imu_orientation[3]);
  out->gyro = Eigen::Vector3d(m.imu_angular_velocity[0], m.imu_angular_velocity[1], m.imu_angular_velocity[2]);
  out->accel =
      Eigen::Vector3d(m.imu_linear_acceleration[0], m.imu_linear_acceleration[1], m.imu_linear_acceleration[2]);
  out->transport_delay_measured = m.transport_delay_measured;
  out->transport_delay_us = m.transport_delay_us;
}

void FromMessage(const board_sensors_t& m, BoardSample* out) {
  out->utime = m.utime;
  out->seq = m.seq;
  out->pad_angle_back = m.pad_angle_back;
  out->pad_angle_front = m.pad_angle_front;
  out->wheel_speed = Eigen::Vector4d(m.wheel_speed[0], m.wheel_speed[1], m.wheel_speed[2], m.wheel_speed[3]);
  out->gyro = Eigen::Vector3d(m.gyro[0], m.gyro[1], m.gyro[2]);
}

void ToMessage(const RobotState& s, robot_state_t* out) {
  out->utime = s.utime;
  out->sample_seq = s.sample_seq;
  CopyOut(s.pelvis_position, out->pelvis_position);
  out->pelvis_orientation[0] = s.pelvis_orientation.w();
  out->pelvis_orientation[1] = s.pelvis_orientation.x();
  out->pelvis_orientation[2] = s.pelvis_orientation.y();
  out->pelvis_orientation[3] = s.pelvis_orientation.z();
  CopyOut(s.pelvis_velocity, out->pelvis_velocity);
  CopyOut(s.pelvis_angular_velocity, out->pelvis_angular_velocity);
  CopyOut(s.joint_position, out->joint_position);
  CopyOut(s.joint_velocity, out->joint_velocity);
  CopyOut(s.spring_deflection, out->spring_deflection);
  for (int i = 0; i < kNumContactPoints; ++i) out->foot_contact[i] = s.foot_contact[i];
  CopyOut(s.pelvis_position_std, out->pelvis_position_std);
  CopyOut(s.pelvis_velocity_std, out->pelvis_velocity_std);
  out->transport_delay_measured = s.transport_delay_measured;
  out->transport_delay_us = s.transport_delay_us;
}

void ToMessage(const BoardState& s, board_state_t* out) {
  out->utime = s.utime;
  out->sample_seq = s.sample_seq;
  out->x = s.x;
  out->y = s.y;
  out->theta = s.theta;
  out->psi = s.psi;
  out->phi_b = s.phi_b;
  out->phi_f = s.phi_f;
  out->xd = s.xd;
  out->yd = s.yd;
  out->thetad = s.thetad;
  out->psid = s.psid;
  out->phi_bd = s.phi_bd;
  out->phi_fd = s.phi_fd;
  out->speed = s.speed;
  out->distance_travelled = s.distance_travelled;
  out->position_std = s.position_std;
}

bool TruthToStates(const ground_truth_t& t, robot_state_t* robot, board_state_t* board) {
  if (!TruthIsWellFormed(t)) return false;
  const bool first = board->utime == 0;
  robot->utime = board->utime = t.utime;
  robot->sample_seq = board->sample_seq = t.sample_seq;
  robot->transport_delay_measured = false;  // ground truth carries no measure: the controller's configured delay
  robot->transport_delay_us = 0;
  for (int i = 0; i < 3; ++i) {
    robot->pelvis_position[i] = t.pelvis_position[i];
    robot->pelvis_velocity[i] = t.pelvis_velocity[i];
    robot->pelvis_angular_velocity[i] = t.pelvis_angular_velocity[i];
    robot->pelvis_position_std[i] = robot->pelvis_velocity_std[i] = 0.0;
  }
  for (int i = 0; i < 4; ++i) robot->pelvis_orientation[i] = t.pelvis_orientation[i];
  for (int i = 0; i < kNumLegJoints; ++i) {
    robot->joint_position[i] = t.joint_position[i];
    robot->joint_velocity[i] = t.joint_velocity[i];
  }
  for (int i = 0; i < kNumSprings; ++i) robot->spring_deflection[i] = t.spring_deflection[i];
  for (int i = 0; i < kNumContactPoints; ++i) robot->foot_contact[i] = t.foot_in_contact[i];

  const double* q = t.board_planar;
  const double* qd = t.board_planar_rate;
  const double previous_x = board->x, previous_y = board->y;
  board->x = q[0];
  board->y = q[1];
  board->theta = q[2];
  board->psi = q[3];
  board->phi_b = q[4];
  board->phi_f = q[5];
  board->xd = qd[0];
  board->yd = qd[1];
  board->thetad = qd[2];
  board->psid = qd[3];
  board->phi_bd = qd[4];
  board->phi_fd = qd[5];
  board->speed = qd[0] * std::cos(q[2]) + qd[1] * std::sin(q[2]);  // signed, along the heading
  if (!first) board->distance_travelled += std::hypot(q[0] - previous_x, q[1] - previous_y);
  board->position_std = 0.0;
  return true;
}

}  // namespace csb::estimator
