// Fits the simplified snakeboard model's J, Jr, Jw and l to a logged board motion with Ceres (windowed single
// shooting, see window_prediction.h), and measures the prediction error of the defaults and of the fit on the
// fitting part of the log and on a held-out part at its end.
//
// The mass is not identifiable from motion alone: scaling m, J, Jr and Jw together scales the ground forces and
// leaves every trajectory unchanged. m is therefore fixed (FitOptions::mass) and the inertias are fitted relative
// to it; the defaults' prediction does not depend on the mass chosen.
#pragma once

#include <array>
#include <string>

#include <csb/snakeboard/parameters.h>

#include "board_trajectory.h"
#include "window_prediction.h"

namespace csb::identify {

struct FitOptions {
  double mass = snakeboard::Parameters{}.m;  // kg, fixed
  // The board's rolling losses, known (identify --coast) and held fixed: the model predicts with them, so a lossy
  // board's slowdown in each window is not put down to the inertias.
  double rolling_resistance = 0.0;
  double rolling_damping = 0.0;               // 1/s
  double window_s = 1.5;                     // length of each shooting window
  double holdout_fraction = 0.3;             // the last part of the log, only predicted, never fitted
  double skip_s = 0.0;                       // seconds at the start of the log left out (settling)
  double velocity_sigma = 0.02;              // m/s, weight of a velocity error
  double heading_sigma = 0.02;               // rad, weight of a heading error
  double prior_sigma = 2.0;                  // log-space width of a weak pull towards the defaults; 0: none
  double accel_half_width = 0.02;            // s, shape accelerations from the logged rates
  PredictionSettings prediction;
  int max_iterations = 50;
  int threads = 1;
  bool progress = false;                     // one line per Ceres iteration on stderr
};

struct PredictionError {
  double rms_velocity = 0.0;  // m/s over every comparison of every window
  double rms_heading = 0.0;   // rad
  int windows = 0;
  int failed_windows = 0;     // the model hit its singular configuration
};

struct FitResult {
  std::string error;          // empty on success
  snakeboard::Parameters defaults, initial, fitted;
  std::array<double, 4> relative_std{};  // 1-sigma of J, Jr, Jw, l relative to the value (NaN when unknown)
  double fit_from = 0, fit_to = 0, test_to = 0;  // s: fitting part [from, to), held-out part [to, test_to)
  PredictionError fit_before, fit_after, test_before, test_after;
  int iterations = 0;
  std::string solver_report;  // Ceres' one-line summary
};

FitResult FitParameters(const BoardTrajectory& trajectory, const FitOptions& options);

PredictionError EvaluatePrediction(const snakeboard::Parameters& params, const BoardTrajectory& trajectory,
                                   const ShapeTrack& shape, const std::vector<Window>& windows,
                                   const PredictionSettings& settings);

}  // namespace csb::identify
