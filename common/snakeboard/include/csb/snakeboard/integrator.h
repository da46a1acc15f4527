// Fixed-step classical Runge-Kutta (RK4) for the snakeboard, followed by a projection of the velocities back
// onto the no-slip constraints (so the residuals stay at round-off instead of drifting at the RK4 truncation
// error). Fixed-size Eigen types only: a step never allocates.
#pragma once

#include "csb/snakeboard/dynamics.h"
#include "csb/snakeboard/gait.h"

namespace csb::snakeboard {

struct StepOptions {
  bool project_velocities = true;
};

struct StepInfo {
  double drift = 0.0;  // max |constraint residual| after the RK4 update, before projection [m/s]
};

// Inputs at the three RK4 sample times t, t + dt/2, t + dt.
struct TorqueSamples {
  Vector3 start = Vector3::Zero(), mid = Vector3::Zero(), end = Vector3::Zero();
};
struct ShapeSamples {
  ShapeSample start, mid, end;
};

// One step of the torque-driven form. On error *state is unchanged.
Status StepTorque(const Parameters& params, const TorqueSamples& torque, double dt, const StepOptions& options,
                  State* state, StepInfo* info = nullptr);

// One step of the shape-prescribed form: integrates (x, y, theta, xd, yd, thd); the shape part of *state is set
// to shape.end exactly. On error *state is unchanged.
Status StepShape(const Parameters& params, const ShapeSamples& shape, double dt, const StepOptions& options,
                 State* state, StepInfo* info = nullptr);

enum class InputMode { kTorque, kShape };

// Convenience for gait-driven runs: samples `gait` at t, t + dt/2, t + dt and steps.
Status StepGait(const Parameters& params, InputMode mode, const SinusoidalGait& gait, double t, double dt,
                const StepOptions& options, State* state, StepInfo* info = nullptr);

}  // namespace csb::snakeboard
