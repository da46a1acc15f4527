// Decides, every tick, whether the controller may command torques or must fall back to damping: stale state
// (nothing new for stale_state_ms), non-finite state, or a pelvis tilt beyond the envelope (latched until reset).
#pragma once

#include <cstdint>

#include "csb/controller/balance_state.h"
#include "csb/controller/controller_config.h"

namespace csb::controller {

enum class SafetyVerdict { kOk, kStale, kNonFinite, kTiltTrip };

const char* ToString(SafetyVerdict v);

class SafetyMonitor {
 public:
  explicit SafetyMonitor(const SafetySettings& settings) : settings_(settings) {}
  // The verdict for acting on `state`, received at wall time now_us (the last state's receipt is remembered).
  SafetyVerdict CheckState(const BalanceState& state, int64_t now_us);
  // The verdict when no new state came: stale once stale_state_ms passed since the last one.
  SafetyVerdict CheckIdle(int64_t now_us) const;
  bool tilt_tripped() const { return tilt_tripped_; }
  void ResetTrip() { tilt_tripped_ = false; }

 private:
  SafetySettings settings_;
  int64_t last_state_us_ = -1;
  bool tilt_tripped_ = false;
};

// True when every number of the robot's pose and velocity (q, v) is finite.
bool StateIsFinite(const BalanceState& s);

// Pelvis tilt from vertical, rad, from the quaternion (w, x, y, z).
double PelvisTilt(const double* quaternion);

}  // namespace csb::controller
