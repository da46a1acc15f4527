// Delay compensation: the state the controller solves for is the measured one carried forward over the delay
// between the sample and the torque it leads to at the joints (the transport to the controller and back, and the
// drives' actuation delay). Every rate is held over the horizon (q + qd h, the pelvis orientation turned by its
// angular velocity, the board's planar state likewise): a first-order predictor, which removes the phase lag of
// the position feedback that a delay of a few milliseconds turns into a sag and an oscillation. The message's
// clock and sample number are kept, so that everything timed by the sample (the ride planner, the operator gate,
// the answer's sample_seq) is unchanged. Nothing is allocated: the predictions live in the predictor. Beyond the
// delay the gains were tuned at, the pelvis rate gain is lowered as well (WithDelayScaledGains, below).
#pragma once

#include <csb/board_state_t.hpp>
#include <csb/robot_state_t.hpp>

#include "csb/controller/controller_config.h"

namespace csb::controller {

class StatePredictor {
 public:
  explicit StatePredictor(const DelayCompensationSettings& settings);
  // The horizon in seconds: 0 when compensation is off.
  double horizon_s() const { return horizon_s_; }
  // The measured state carried forward by the horizon; the returned reference stays valid until the next call.
  const robot_state_t& Predict(const robot_state_t& measured);
  const board_state_t& Predict(const board_state_t& measured);

 private:
  double horizon_s_;
  robot_state_t robot_{};
  board_state_t board_{};
};

// The config with its gains as the delay asks: the pelvis rate gain dr scaled by rate_gain_tuned_delay_ms over
// the prediction horizon when the horizon is the longer (a rate loop's phase lag at its crossover grows with
// crossover times delay, and the crossover with the gain), else the config unchanged. Measured: with 3 ms +-1 ms
// of added state delay the shipped dr rocks the pelvis on the feet until they slip and Cassie falls.
ControllerConfig WithDelayScaledGains(const ControllerConfig& config);

// Turns the quaternion q (w, x, y, z; body in world) by the body-frame angular velocity omega for h seconds:
// q * exp(omega h / 2), normalised.
void RotateByBodyRate(const double omega[3], double h, double q[4]);

}  // namespace csb::controller
