#include "csb/controller/safety_monitor.h"

#include <cmath>

namespace csb::controller {

const char* ToString(SafetyVerdict v) {
  switch (v) {
    case SafetyVerdict::kOk: return "ok";
    case SafetyVerdict::kStale: return "stale state: damping";
    case SafetyVerdict::kNonFinite: return "non-finite state: damping";
    case SafetyVerdict::kTiltTrip: return "pelvis tilt beyond the envelope: damping (latched)";
  }
  return "unknown";
}

// The robot's part only: the board's angles are checked where its state arrives.
bool StateIsFinite(const BalanceState& s) { return s.q.allFinite() && s.v.allFinite(); }

double PelvisTilt(const double* q) {
  // Scaled by its largest component first, so that squaring cannot overflow (a huge but finite quaternion would
  // make the norm infinite and the tilt NaN) nor underflow; a quaternion of zeros or non-finite values has no
  // orientation, which reads as fully tilted.
  double scale = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(q[i])) return M_PI;
    scale = std::fmax(scale, std::fabs(q[i]));
  }
  if (!(scale > 0.0)) return M_PI;
  const double w = q[0] / scale, x = q[1] / scale, y = q[2] / scale, z = q[3] / scale;
  const double n2 = w * w + x * x + y * y + z * z;  // in [1, 4]
  // z-z element of the rotation matrix: cos(tilt).
  const double czz = 1.0 - 2.0 * (x * x + y * y) / n2;
  return std::acos(std::fmax(-1.0, std::fmin(1.0, czz)));
}

SafetyVerdict SafetyMonitor::CheckState(const BalanceState& state, int64_t now_us) {
  if (!StateIsFinite(state)) return SafetyVerdict::kNonFinite;
  last_state_us_ = now_us;
  if (PelvisTilt(state.q.data() + cassie_model::kPelvisQuaternionQ) > settings_.max_tilt_rad) tilt_tripped_ = true;
  return tilt_tripped_ ? SafetyVerdict::kTiltTrip : SafetyVerdict::kOk;
}

SafetyVerdict SafetyMonitor::CheckIdle(int64_t now_us) const {
  if (tilt_tripped_) return SafetyVerdict::kTiltTrip;
  if (last_state_us_ < 0) return SafetyVerdict::kOk;  // nothing yet: nothing to act on
  return now_us - last_state_us_ > settings_.stale_state_ms * 1000 ? SafetyVerdict::kStale : SafetyVerdict::kOk;
}

}  // namespace csb::controller
