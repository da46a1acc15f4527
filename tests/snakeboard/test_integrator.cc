#include "csb/snakeboard/integrator.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "test_util.h"

namespace csb::snakeboard {
namespace {

TEST(Integrator, ConstraintResidualsStayAtRoundOffOverALongDriveRun) {
  Parameters params;
  const SinusoidalGait gait = PresetGait(GaitPreset::kDriveLiterature);
  State state;
  SetShape(gait.Shape(0.0), &state);
  const double dt = 1e-3;
  double worst = 0.0, worst_drift = 0.0;
  for (int k = 0; k < 100000; ++k) {  // 100 s, about 16 gait cycles
    StepInfo info;
    ASSERT_EQ(StepGait(params, InputMode::kShape, gait, k * dt, dt, StepOptions{}, &state, &info), Status::kOk);
    worst = std::max(worst, ConstraintResidual(params, state).cwiseAbs().maxCoeff());
    worst_drift = std::max(worst_drift, info.drift);
  }
  const double speed = state.qd.head<2>().norm();
  ASSERT_GT(speed, 0.1);  // the run really moves
  EXPECT_LT(worst, 1e-13 * std::max(1.0, speed));
  // Without the projection each RK4 step would leave a truncation-level drift, far above round-off only for
  // large steps; at dt = 1 ms it is also tiny.
  EXPECT_LT(worst_drift, 1e-9);
}

TEST(Integrator, WithoutProjectionTheDriftIsTheRk4TruncationError) {
  Parameters params;
  const SinusoidalGait gait = PresetGait(GaitPreset::kParking);
  StepOptions raw;
  raw.project_velocities = false;
  double drift[2] = {0.0, 0.0};
  const double dts[2] = {0.02, 0.01};
  for (int run = 0; run < 2; ++run) {
    State state;
    SetShape(gait.Shape(0.0), &state);
    const int steps = static_cast<int>(std::lround(2 * M_PI / dts[run]));
    for (int k = 0; k < steps; ++k) {
      ASSERT_EQ(StepGait(params, InputMode::kShape, gait, k * dts[run], dts[run], raw, &state), Status::kOk);
    }
    drift[run] = ConstraintResidual(params, state).cwiseAbs().maxCoeff();
  }
  // Halving the step divides the accumulated drift by 2^4 to 2^5 (fourth-order method; the drift of each step
  // is a local error, O(dt^5), and partly cancels over a cycle).
  EXPECT_GT(drift[0] / drift[1], 12.0);
  EXPECT_LT(drift[0] / drift[1], 40.0);
}

// Zero torques on flat ground: no work is done (the constraint forces are workless), so the kinetic energy is a
// constant of the motion. The free pads keep their absolute heading while the board turns, so their relative
// angles sweep through pi/2 several times in this run, where the motion is fastest. RK4's global error is
// C dt^4: the bound is a relative energy error below 2e-6 over 10 s at dt = 1 ms (measured 5e-7), shrinking by
// about 2^4 when the step is halved. The projection removes energy only at O(drift^2).
double WorstRelativeEnergyError(double dt) {
  Parameters params;
  State state;
  state.q << 0.0, 0.0, 0.4, 0.0, 0.3, -0.5;
  state.qd << 0.6, -0.3, 0.3, 1.0, -0.2, 0.1;
  EXPECT_EQ(ProjectOntoConstraints(params, ProjectionMode::kAllVelocities, &state), Status::kOk);
  const double initial = KineticEnergy(params, state);
  EXPECT_GT(initial, 0.1);
  double worst = 0.0;
  const TorqueSamples zero{Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
  const long steps = std::lround(10.0 / dt);
  for (long k = 0; k < steps; ++k) {
    if (StepTorque(params, zero, dt, StepOptions{}, &state) != Status::kOk) {
      ADD_FAILURE() << "step failed at t = " << k * dt;
      return INFINITY;
    }
    worst = std::max(worst, std::abs(KineticEnergy(params, state) - initial) / initial);
  }
  EXPECT_GT(state.qd.head<2>().norm(), 1e-3);  // still rolling
  return worst;
}

TEST(Integrator, ZeroTorqueOnFlatGroundConservesKineticEnergy) {
  const double coarse = WorstRelativeEnergyError(2e-3);
  const double fine = WorstRelativeEnergyError(1e-3);
  EXPECT_LT(fine, 2e-6);
  EXPECT_GT(coarse / fine, 10.0);  // fourth order: about 16
  EXPECT_LT(coarse / fine, 24.0);
}

TEST(Integrator, HeldShapeConservesKineticEnergy) {
  Parameters params;
  const SinusoidalGait held = test::ConstantShape(0.0, -0.2, 0.35);
  State state;
  SetShape(held.Shape(0.0), &state);
  state.qd.head<3>() = Vector3(1.0, 0.2, 0.0);
  ASSERT_EQ(ProjectOntoConstraints(params, ProjectionMode::kGroupVelocities, &state), Status::kOk);
  const double initial = KineticEnergy(params, state);
  for (int k = 0; k < 10000; ++k) {
    ASSERT_EQ(StepGait(params, InputMode::kShape, held, k * 1e-3, 1e-3, StepOptions{}, &state), Status::kOk);
  }
  EXPECT_NEAR(KineticEnergy(params, state), initial, 1e-10 * initial);
}

// Zero torques with the wheels' losses: the kinetic energy never grows, step after step, and what it loses is
// the work of the two axle forces (each -(Crr N tanh(v / v0) + m b v / 2) at its rolling speed v), integrated
// here by the trapezoidal rule over the 1 ms steps.
TEST(Integrator, ZeroTorqueWithRollingLossesLosesExactlyTheLossesWork) {
  Parameters params;
  params.rolling_resistance = 0.01;
  params.rolling_damping = 0.05;
  State state;
  state.q << 0.0, 0.0, 0.4, 0.0, 0.3, -0.5;
  state.qd << 0.6, -0.3, 0.3, 1.0, -0.2, 0.1;
  ASSERT_EQ(ProjectOntoConstraints(params, ProjectionMode::kAllVelocities, &state), Status::kOk);
  const auto loss_power = [&](const State& s) {
    double power = 0.0;
    for (const auto& [offset, phi] : {std::pair{-params.l, s.q[kPhiB]}, std::pair{params.l, s.q[kPhiF]}}) {
      const double th = s.q[kTheta], thd = s.qd[kTheta];
      const double v = std::cos(th + phi) * (s.qd[kX] - offset * std::sin(th) * thd) +
                       std::sin(th + phi) * (s.qd[kY] + offset * std::cos(th) * thd);
      const double normal = 0.5 * params.m * params.g;
      power -= (params.rolling_resistance * normal * std::tanh(v / kRollingSmoothingSpeed) +
                0.5 * params.m * params.rolling_damping * v) *
               v;
    }
    return power;
  };
  const double initial = KineticEnergy(params, state);
  const TorqueSamples zero{Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
  const double dt = 1e-3;
  double previous = initial, work = 0.0, largest_rise = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double p0 = loss_power(state);
    ASSERT_EQ(StepTorque(params, zero, dt, StepOptions{}, &state), Status::kOk) << "t = " << k * dt;
    work += 0.5 * dt * (p0 + loss_power(state));
    const double energy = KineticEnergy(params, state);
    largest_rise = std::max(largest_rise, energy - previous);
    previous = energy;
  }
  EXPECT_LT(largest_rise, 1e-14 * initial) << "the kinetic energy grew in some step";
  EXPECT_LT(work, -0.2 * initial) << "the losses took a fifth of the energy at least";
  EXPECT_NEAR(previous - initial, work, 1e-4 * std::abs(work));
}

// A straight board coasting from 1 m/s: u(t) = (u0 + c/b) exp(-b t) - c/b with c = g Crr, until it stops at
// t = ln(1 + b u0 / c) / b (14.05 s here); then it stays at rest.
TEST(Integrator, StraightCoastFollowsTheClosedFormAndComesToRest) {
  Parameters params;
  params.rolling_resistance = 0.005;
  params.rolling_damping = 0.05;
  const SinusoidalGait straight = test::ConstantShape(0.0, 0.0, 0.0);
  State state;
  state.q[kTheta] = 1.2;
  state.qd << std::cos(1.2), std::sin(1.2), 0.0, 0.0, 0.0, 0.0;
  const double c = params.g * params.rolling_resistance, b = params.rolling_damping;
  const double stop = std::log(1.0 + b / c) / b;
  ASSERT_NEAR(stop, 14.05, 0.01);
  double t = 0.0;
  for (int k = 0; k < 16500; ++k, t = k * 1e-3) {
    const double u = state.qd[kX] * std::cos(1.2) + state.qd[kY] * std::sin(1.2);
    if (k % 1000 == 0 && t < stop - 0.5) {  // u above 0.02 m/s, where tanh(u / v0) is 1 to 1e-3
      EXPECT_NEAR(u, (1.0 + c / b) * std::exp(-b * t) - c / b, 1e-4) << "t = " << t;
    }
    ASSERT_EQ(StepGait(params, InputMode::kShape, straight, t, 1e-3, StepOptions{}, &state), Status::kOk);
  }
  EXPECT_LT(state.qd.head<2>().norm(), 2e-3) << "at rest 2.4 s after the stop";
  EXPECT_NEAR(state.q[kTheta], 1.2, 1e-12) << "straight";
}

TEST(Integrator, JumpingOverTheSingularConfigurationIsReported) {
  Parameters params;
  // Crab motion with both pads turning fast through pi/2: a 10 ms step jumps across the singular band.
  State state;
  state.q[kPhiB] = state.q[kPhiF] = M_PI / 2 - 0.05;
  const ShapeSample start{Vector3(0, M_PI / 2 - 0.05, M_PI / 2 - 0.05), Vector3(0, 10, 10), Vector3::Zero()};
  const ShapeSample mid{Vector3(0, M_PI / 2, M_PI / 2), Vector3(0, 10, 10), Vector3::Zero()};
  const ShapeSample end{Vector3(0, M_PI / 2 + 0.05, M_PI / 2 + 0.05), Vector3(0, 10, 10), Vector3::Zero()};
  // The midpoint sample itself is singular; shift it off the band so only the crossing can be detected.
  ShapeSample mid_off = mid;
  mid_off.value[1] = mid_off.value[2] = M_PI / 2 - 0.01;
  EXPECT_EQ(StepShape(params, ShapeSamples{start, mid, end}, 0.01, StepOptions{}, &state),
            Status::kSingularConfiguration);
  EXPECT_EQ(StepShape(params, ShapeSamples{start, mid_off, end}, 0.01, StepOptions{}, &state),
            Status::kSingularConfiguration);
  EXPECT_NEAR(state.q[kPhiB], M_PI / 2 - 0.05, 1e-15);  // unchanged
}

TEST(Integrator, ErrorsLeaveTheStateUntouched) {
  Parameters params;
  State state;
  state.q << 1.0, 2.0, 0.0, 0.0, M_PI / 2, M_PI / 2;
  const State before = state;
  const TorqueSamples zero{Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
  EXPECT_EQ(StepTorque(params, zero, 1e-3, StepOptions{}, &state), Status::kSingularConfiguration);
  EXPECT_EQ(state.q, before.q);
  state.q[kPhiB] = 0.0;
  const TorqueSamples bad{Vector3(NAN, 0, 0), Vector3::Zero(), Vector3::Zero()};
  EXPECT_EQ(StepTorque(params, bad, 1e-3, StepOptions{}, &state), Status::kNonFiniteInput);
  EXPECT_EQ(StepTorque(params, zero, 0.0, StepOptions{}, &state), Status::kNonFiniteInput);
  EXPECT_TRUE(state.qd.isZero());
}

}  // namespace
}  // namespace csb::snakeboard
