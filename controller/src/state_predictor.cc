#include "csb/controller/state_predictor.h"

#include <algorithm>
#include <cmath>

#include <csb/cassie_joints.h>

namespace csb::controller {

namespace {

double HorizonMs(const DelayCompensationSettings& s, double transport_ms) {
  return std::min(s.actuation_delay_ms + std::max(0.0, transport_ms), kMaxPredictionHorizonMs);
}

}  // namespace

StatePredictor::StatePredictor(const DelayCompensationSettings& settings)
    : settings_(settings),
      horizon_s_(settings.enabled ? 1e-3 * HorizonMs(settings, settings.transport_delay_ms) : 0.0) {}

bool StatePredictor::UpdateHorizon(const robot_state_t& state) {
  if (!settings_.enabled) return false;
  on_measured_ = settings_.transport_delay_measured && state.transport_delay_measured;
  const double transport_ms = on_measured_ ? 1e-3 * state.transport_delay_us : settings_.transport_delay_ms;
  const double horizon_s = 1e-3 * HorizonMs(settings_, transport_ms);
  if (horizon_s == horizon_s_) return false;
  horizon_s_ = horizon_s;
  return true;
}

double RateGainScale(const DelayCompensationSettings& settings, double horizon_s) {
  const double horizon_ms = 1e3 * horizon_s;
  const double tuned_ms = settings.rate_gain_tuned_delay_ms;
  if (!settings.enabled || !(horizon_ms > tuned_ms) || !(tuned_ms > 0)) return 1.0;
  return tuned_ms / horizon_ms;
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
