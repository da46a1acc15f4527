// The board's rolling losses fitted to a coast-down: the rider standing on the board, no drive gait, the board
// rolling out along its heading. The speed u along the heading then obeys
//   du/dt = -(g sin(slope) + g cos(slope) Crr + b u)
// (the simplified model's rolling resistance Crr and rolling damping b, docs/snakeboard.md). Integrated from the
// start of the fit, with s the distance rolled along the heading:
//   u(t) = u0 - c t - b s(t),   c = g (sin(slope) + cos(slope) Crr)
// which is linear in (u0, c, b): an ordinary least-squares fit with no differentiation of a noisy speed.
//
// The pad pivots' dry friction is not in this equation: while the board coasts straight the pads barely turn, so
// the pivots take almost no power from the motion and a coast-down cannot measure them. The fit reports how much
// the pads turned (mean |rate| of each) so that the user can see it.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include <csb/geometry.h>

#include <csb/snakeboard/parameters.h>

#include "board_trajectory.h"

namespace csb::identify {

struct CoastOptions {
  double skip_s = 1.0;        // s from the log's start to the coast's (the rider settling on the rolling board)
  double until_s = INFINITY;  // s from the log's start: the fit ends here at the latest
  double min_speed = 0.1;     // m/s: the fit ends where the speed first falls below this (the stop)
  double slope = 0.0;         // rad, the floor's known slope along the direction of travel, positive uphill
  double g = kGravity;        // m/s^2
  bool fit_damping = true;    // false: b fixed at 0, only Crr fitted
};

struct CoastResult {
  std::string error;                 // empty on success
  double rolling_resistance = 0.0;   // Crr
  double rolling_damping = 0.0;      // b [1/s]
  double rolling_resistance_std = 0.0, rolling_damping_std = 0.0;  // 1-sigma, absolute
  double constant_deceleration = 0.0;  // c [m/s^2]: g (sin(slope) + cos(slope) Crr)
  double fit_from = 0.0, fit_to = 0.0;  // s of the trajectory
  int samples = 0;
  double start_speed = 0.0, end_speed = 0.0;  // m/s along the direction of travel, at fit_from and fit_to
  double direction = 1.0;            // +1 the board rolled forward (towards its front pad), -1 backwards
  double rms_speed_residual = 0.0;   // m/s
  double heading_change = 0.0;       // rad over the fit: how straight the coast was
  double pad_rate_mean_abs_b = 0.0, pad_rate_mean_abs_f = 0.0;  // rad/s, mean |phi_b'|, |phi_f'|
};

// Fits Crr and b to the coast-down in the trajectory. Errors (in result.error): a trajectory that does not roll at
// least min_speed after skip_s, too few samples before the stop (under 1 s of coasting), or a fit that is not
// determined (no speed change).
CoastResult FitCoastDown(const BoardTrajectory& trajectory, const CoastOptions& options);

// The YAML tools/identify --coast writes: a "snakeboard:" section with the two losses
// (csb::snakeboard::LoadParametersYaml reads it; the other parameters keep the reader's values) and a "coast:"
// section that records the fit. With base (an earlier fit's parameters), the section holds every parameter of
// base with the two losses replaced, so one file carries both fits.
std::string CoastYaml(const CoastResult& result, const CoastOptions& options, const std::string& log_path,
                      const std::string& channel, const std::optional<snakeboard::Parameters>& base = std::nullopt);

std::string CoastSummary(const CoastResult& result);

}  // namespace csb::identify
