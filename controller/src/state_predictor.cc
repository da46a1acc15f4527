#include "csb/controller/state_predictor.h"

#include <cmath>

#include <csb/cassie_joints.h>

namespace csb::controller {

StatePredictor::StatePredictor(const DelayCompensationSettings& settings)
    : horizon_s_(settings.enabled ? 1e-3 * (settings.actuation_delay_ms + settings.transport_delay_ms) : 0.0) {}

ControllerConfig WithDelayScaledGains(const ControllerConfig& config) {
  ControllerConfig scaled = config;
  const double horizon_ms = 1e3 * StatePredictor(config.delay_compensation).horizon_s();
  const double tuned_ms = config.delay_compensation.rate_gain_tuned_delay_ms;
  if (horizon_ms > tuned_ms && tuned_ms > 0) scaled.gains.dr *= tuned_ms / horizon_ms;
  return scaled;
}

void RotateByBodyRate(const double omega[3], double h, double q[4]) {
  const double angle = h * std::sqrt(omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2]);
  if (!(angle > 0.0) || !std::isfinite(angle)) return;  // no rotation, or nothing a prediction should act on
  const double s = std::sin(0.5 * angle) / angle * h;   // the unit axis times sin(angle / 2), from omega
  const double dw = std::cos(0.5 * angle), dx = s * omega[0], dy = s * omega[1], dz = s * omega[2];
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  q[0] = w * dw - x * dx - y * dy - z * dz;
  q[1] = w * dx + x * dw + y * dz - z * dy;
  q[2] = w * dy - x * dz + y * dw + z * dx;
  q[3] = w * dz + x * dy - y * dx + z * dw;
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n > 0.0 && std::isfinite(n))
    for (int i = 0; i < 4; ++i) q[i] /= n;
}

const robot_state_t& StatePredictor::Predict(const robot_state_t& measured) {
  robot_ = measured;
  if (horizon_s_ <= 0.0) return robot_;
  const double h = horizon_s_;
  for (int i = 0; i < 3; ++i) robot_.pelvis_position[i] += h * measured.pelvis_velocity[i];
  RotateByBodyRate(measured.pelvis_angular_velocity, h, robot_.pelvis_orientation);
  for (int j = 0; j < kNumLegJoints; ++j) robot_.joint_position[j] += h * measured.joint_velocity[j];
  return robot_;
}

const board_state_t& StatePredictor::Predict(const board_state_t& measured) {
  board_ = measured;
  if (horizon_s_ <= 0.0) return board_;
  const double h = horizon_s_;
  board_.x += h * measured.xd;
  board_.y += h * measured.yd;
  board_.theta += h * measured.thetad;
  board_.psi += h * measured.psid;
  board_.phi_b += h * measured.phi_bd;
  board_.phi_f += h * measured.phi_fd;
  return board_;
}

}  // namespace csb::controller
