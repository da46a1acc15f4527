#include "csb/controller/gait_sway.h"

#include <algorithm>
#include <cmath>

namespace csb::controller {

void GaitSway::Reset() {
  for (int a = 0; a < 2; ++a) sin_[a].Reset(), cos_[a].Reset();
  displacement_.setZero(), velocity_.setZero(), acceleration_.setZero();
  w_ = 0.0;
}

void GaitSway::Update(const Eigen::Vector2d& velocity, double phase, double w, double dt) {
  if (!(w > 0.0) || !(dt > 0.0) || !velocity.allFinite() || !std::isfinite(phase)) {
    Reset();
    return;
  }
  w_ = w;
  const int window = static_cast<int>(std::lround(2.0 * M_PI / w / dt));
  const double s = std::sin(phase), c = std::cos(phase);
  for (int a = 0; a < 2; ++a) {
    sin_[a].Push(2.0 * velocity[a] * s, window, dt);
    cos_[a].Push(2.0 * velocity[a] * c, window, dt);
  }
  // Until a whole period has been seen the harmonic is not known: no sway.
  if (sin_[0].count() < window) {
    displacement_.setZero(), velocity_.setZero(), acceleration_.setZero();
    return;
  }
  for (int a = 0; a < 2; ++a) {
    // v(t) = U_s sin + U_c cos; its integral and derivative at the present phase.
    const double us = sin_[a].mean(), uc = cos_[a].mean();
    velocity_[a] = us * s + uc * c;
    displacement_[a] = (-us * c + uc * s) / w;
    acceleration_[a] = w * (us * c - uc * s);
  }
}

SwayReference GaitSway::Reference(double com_height, double gravity, double share) const {
  SwayReference r;
  if (!(w_ > 0.0) || !(com_height > 0.0)) return r;
  const double ratio = w_ * w_ * com_height / gravity;  // w^2 / w0^2
  const double k = ratio / (1.0 + ratio);
  const double s = std::clamp(share, 0.0, 1.0);
  r.offset = -s * k * displacement_;
  r.velocity = -s * k * velocity_;
  // The CoM's own acceleration on the path (1 - k) times the sway's, fed forward; without it (share 0) the PD
  // alone makes the CoM follow the feet, as before.
  r.acceleration = s * (1.0 - k) * acceleration_;
  return r;
}

}  // namespace csb::controller
