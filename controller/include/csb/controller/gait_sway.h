// The board's periodic sway at the drive gait's frequency, and the share of it the rider's CoM should follow so
// that the centre of pressure stays at the feet's centre.
//
// The drive gait rocks the board's heading and swings a pad every period, so the feet under the rider move sideways
// (and surge along the board) at the gait frequency w. A CoM held to the feet's centre by the balance law's PD must
// be accelerated by w^2 times that sway, and the force to do it moves the centre of pressure toe to heel by h/g
// times the acceleration: the balance budget the gait's amplitudes are held to. The gait is periodic and its phase
// is the planner's own, so the sway is known a period ahead: with the feet at y_f = A sin(w t) the CoM path
// y_c = A / (1 + w^2 / w0^2) sin(w t) (w0^2 = g / h, the linear inverted pendulum) keeps the centre of pressure
// y_c - y_c'' / w0^2 at y_f, the feet's centre, throughout the period. So the CoM reference is moved off the feet's
// centre by -k times the sway, k = (w^2 / w0^2) / (1 + w^2 / w0^2) (0.76 at w = 6 rad/s, h = 0.86 m), and the CoM's
// own acceleration, (1 - k) times the sway's, is fed forward.
//
// The sway is measured, not modelled: the board's horizontal velocity is demodulated at the gait's phase over one
// period (exact for a steady gait, and blind to the mean speed), which gives its first harmonic; the displacement
// and acceleration follow analytically. Fixed storage: Update() neither allocates nor locks.
#pragma once

#include <Eigen/Core>

#include "csb/controller/cycle_average.h"

namespace csb::controller {

struct SwayReference {
  Eigen::Vector2d offset{0.0, 0.0};        // m, world: added to the CoM reference (-k times the sway)
  Eigen::Vector2d velocity{0.0, 0.0};      // m/s, world: its rate, added to the feet's velocity the CoM damps to
  Eigen::Vector2d acceleration{0.0, 0.0};  // m/s^2, world: the CoM's own acceleration on that path (feedforward)
};

class GaitSway {
 public:
  // velocity: the board's horizontal velocity (world); phase, w: the gait's (sin(phase) drives the rotor and the
  // pads); dt: the sample period. A w of 0 (no gait) forgets the sway.
  void Update(const Eigen::Vector2d& velocity, double phase, double w, double dt);
  void Reset();

  // First harmonic of the board's motion at the gait frequency, world, at the phase of the last update.
  const Eigen::Vector2d& displacement() const { return displacement_; }
  const Eigen::Vector2d& velocity() const { return velocity_; }
  const Eigen::Vector2d& acceleration() const { return acceleration_; }
  double frequency() const { return w_; }

  // The CoM's share of the sway for a CoM height h (m) and gravity g: the offset -k displacement, the velocity
  // -k velocity and the feedforward (1 - k) acceleration, each scaled by `share` in [0, 1] (1: the full pendulum
  // solution, 0: nothing, the CoM follows the feet through the balance law's PD as before).
  SwayReference Reference(double com_height, double gravity, double share) const;

 private:
  // Per axis: means over one period of 2 v sin(phase) and 2 v cos(phase).
  CycleAverage sin_[2], cos_[2];
  Eigen::Vector2d displacement_{0.0, 0.0}, velocity_{0.0, 0.0}, acceleration_{0.0, 0.0};
  double w_ = 0.0;
};

}  // namespace csb::controller
