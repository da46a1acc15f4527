// Delay compensation: the state the controller solves for is the measured one carried forward over the delay
// between the sample and the torque it leads to at the joints (the transport to the controller and back, and the
// drives' actuation delay). Every rate is held over the horizon (q + qd h, the pelvis orientation turned by its
// angular velocity, the board's planar state likewise): a first-order predictor, which removes the phase lag of
// the position feedback that a delay of a few milliseconds turns into a sag and an oscillation. The message's
// clock and sample number are kept, so that everything timed by the sample (the ride planner, the operator gate,
// the answer's sample_seq) is unchanged. The horizon is the configured actuation delay plus the transport delay
// the bridge measured and carried on the robot state (or the configured one when none is measured), taken afresh
// from each state. Nothing is allocated: the predictions live in the predictor. Beyond the delay the gains were
// tuned at, the pelvis rate gain is lowered as well (RateGainScale, below).
#pragma once

#include <csb/board_state_t.hpp>
#include <csb/robot_state_t.hpp>

#include "csb/controller/controller_config.h"

namespace csb::controller {

class StatePredictor {
 public:
  // The horizon starts at the configured delays (actuation + transport_delay_ms).
  explicit StatePredictor(const DelayCompensationSettings& settings);
  // The horizon for this state: the actuation delay plus the transport delay measured and carried on it when the
  // settings take the measured one and the state has one, else plus the configured transport delay; at most
  // kMaxPredictionHorizonMs in all. Returns whether the horizon changed.
  bool UpdateHorizon(const robot_state_t& state);
  // The horizon in seconds: 0 when compensation is off.
  double horizon_s() const { return horizon_s_; }
  // Whether the horizon in use rests on a measured transport delay (false: the configured one, or compensation off).
  bool on_measured_delay() const { return on_measured_; }
  // The measured state carried forward by the horizon; the returned reference stays valid until the next call.
  const robot_state_t& Predict(const robot_state_t& measured);
  const board_state_t& Predict(const board_state_t& measured);

 private:
  DelayCompensationSettings settings_;
  double horizon_s_ = 0;
  bool on_measured_ = false;
  robot_state_t robot_{};
  board_state_t board_{};
};

// The factor on the pelvis rate gain dr for a prediction horizon: rate_gain_tuned_delay_ms over the horizon when
// the horizon is the longer (a rate loop's phase lag at its crossover grows with crossover times delay, and the
// crossover with the gain), else 1; 1 when compensation is off. Measured: with 3 ms +-1 ms of added state delay the
// shipped dr rocks the pelvis on the feet until they slip and Cassie falls.
double RateGainScale(const DelayCompensationSettings& settings, double horizon_s);

// Turns the quaternion q (w, x, y, z; body in world) by the body-frame angular velocity omega for h seconds:
// q * exp(omega h / 2), normalised.
void RotateByBodyRate(const double omega[3], double h, double q[4]);

}  // namespace csb::controller
