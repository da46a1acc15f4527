// The riding gaits and outer loops of paper section IV on top of the balance law: the drive gait through the hip
// yaw joints and the pelvis yaw (rotor), the speed loop (eq. 19), the heading loop (eq. 20), the lateral X-Y loop
// (eq. 17, here as a cascade onto the heading loop) and the lean into turns (eqs. 21-24).
//
// Gait, with the front-pad leg f and the back-pad leg b (the pads follow the feet: phi = psi + hip yaw), for a signed
// thrust command a from the speed loop:
//   forward (a > 0):  psi_d = a_r sin(w t),  phi_f = c + 2 a_p sin(w t),  phi_b = -c
//   backward (a < 0): psi_d = a_r sin(w t),  phi_f = c,                   phi_b = -c + 2 |a_p| sin(w t)
// The rotor in phase with a swinging pad pushes the board towards that pad (simplified model: common/snakeboard),
// so the backward gait brakes a board rolling forward. a_r = min(|a|, rotor limit), a_p = a within the no-slip
// limit; w rises with speed. The offset c steers (front pad +c, back pad -c turns left). Amplitudes are limited so
// that every hip stays inside its range.
#pragma once

#include <array>
#include <cstdint>

#include "csb/controller/balance_controller.h"
#include "csb/controller/cycle_average.h"
#include "csb/controller/gait_sway.h"
#include "csb/controller/path_follower.h"
#include "csb/controller/ride_inputs.h"
#include "csb/controller/ride_settings.h"

namespace csb::controller {

struct RideDebug {
  double phase = 0, amplitude = 0, offset = 0, lean = 0, curvature = 0;
  double rotor_amplitude = 0, pad_amplitude = 0, frequency = 0;
};

class RidePlanner {
 public:
  explicit RidePlanner(const RideSettings& s) : s_(s) {}
  // The operator's command as the operator gate took it, with its path (followed from the start when it differs
  // from the one held).
  void SetCommand(const RideCommand& command, const PathPoints& path) {
    cmd_ = command, have_cmd_ = true;
    path_.SetPath(path.x, path.y, path.count, path.closed);
  }
  // The delay the state is predicted over (actuation + transport, s): the sway's CoM path fades out over long ones.
  void SetPredictionHorizon(double seconds) { horizon_s_ = seconds; }
  // One control tick at message time utime: fills the gait part of `ref` (heading fields are set by the caller).
  // riding: a board state came for this tick; command_fresh: the last command taken is within the operator timeout
  // (the gate's judgement), else the planner stands. hip_yaw: the measured hip-yaw angles (left, right), for the
  // feet's slip on the pads.
  void Update(int64_t utime, bool riding, bool command_fresh, const BoardState& board,
              const std::array<double, 2>& hip_yaw, BalanceReference* ref, RideDebug* debug);

 private:
  double Offset(const BoardState& board, double dt, bool active);
  // Heading and lateral errors in the frame of the operator's path (the X-Y loop generalised), and the curvature
  // ahead as the steering's feedforward.
  void PathErrors(double* heading_error, double* rate_error, double* lateral_term, double* curvature_ff);
  // The operator's speed; on a path, falling to zero at its end.
  double DesiredSpeed() const;
  // Amplitudes of one gait: rotor, the swinging pad's half swing (signed), and the two hips' swings.
  struct Gait {
    double rotor = 0, pad = 0, front = 0, back = 0;
  };
  // braking: the swing is held to brake_pad_amplitude_max instead of pad_amplitude_max.
  Gait ShapeGait(double a, double c, double speed, double w, bool braking) const;
  double NoSlipAmplitude(double speed, double budget) const;
  double SwingBudget(double speed, double c) const;
  // Whether the gait's thrust (amplitude_) is against the asked direction of travel, or, asked to stop
  // (desired_speed 0), against the motion: braking, for the swing's limit and the gait's frequency alike.
  bool Brakes(double desired_speed, double speed, bool speed_loop) const;
  double Frequency(double speed, bool braking) const;
  void AverageOverCycle(const BoardState& board, double dt, bool braking);

  RideSettings s_;
  RideCommand cmd_{};
  bool have_cmd_ = false;
  int64_t last_utime_ = -1;
  double phase_ = 0, amplitude_ = 0, offset_ = 0, speed_integral_ = 0;
  double phi_b_filtered_ = 0, phi_f_filtered_ = 0;
  std::array<double, 2> pad_slip_{};  // pad angle - (psi + hip yaw), per leg, low-passed
  // The steering loops act on means over one gait period, of the board and of the references alike.
  CycleAverage heading_, heading_d_, lateral_, lateral_d_;
  CycleAverage position_y_;  // the board's world y, for the path frame (lateral_ holds x)
  GaitSway sway_;            // the board's sway at the gait frequency, which the CoM rides out
  double horizon_s_ = 0.0;   // the controller's prediction horizon, s
  double SwayShare() const;
  PathFollower path_;
  PathTracking tracking_;
  double speed_ = 0;
  double last_theta_ = 0, theta_unwrapped_ = 0, last_theta_d_ = 0, theta_d_unwrapped_ = 0;
  bool have_heading_ = false;
  bool braking_to_rest_ = false;  // asked to stand (or no fresh command) on a rolling board: braking first
};

}  // namespace csb::controller
