#include "csb/snakeboard/dynamics.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

namespace csb::snakeboard {
namespace {

State MovingState(double phi_b, double phi_f) {
  State state;
  state.q << 0.3, -0.2, 0.7, 0.1, phi_b, phi_f;
  state.qd << 0.4, 0.1, 0.3, 0.5, -0.2, 0.6;
  return state;
}

// Velocity of an axle point (x, y) + offset (cos theta, sin theta), projected on that axle's lateral normal.
double LateralSlip(const State& s, double offset, double phi) {
  const double th = s.q[kTheta], thd = s.qd[kTheta];
  const double vx = s.qd[kX] - offset * std::sin(th) * thd;
  const double vy = s.qd[kY] + offset * std::cos(th) * thd;
  return -std::sin(th + phi) * vx + std::cos(th + phi) * vy;
}

TEST(Dynamics, ConstraintRowsAreTheLateralSlipOfEachAxle) {
  Parameters params;
  const State s = MovingState(0.2, -0.4);
  const Vector2 residual = ConstraintResidual(params, s);
  // Back axle at -l, front at +l: the front row carries +l cos(phi_f) (the printed eq. 3 has "- l").
  EXPECT_NEAR(residual[0], LateralSlip(s, -params.l, s.q[kPhiB]), 1e-15);
  EXPECT_NEAR(residual[1], LateralSlip(s, params.l, s.q[kPhiF]), 1e-15);
}

TEST(Dynamics, AccelerationsKeepTheConstraintsSatisfiedToSecondOrder) {
  Parameters params;
  State s = MovingState(0.25, -0.35);
  ASSERT_EQ(ProjectOntoConstraints(params, ProjectionMode::kAllVelocities, &s), Status::kOk);
  ASSERT_LT(ConstraintResidual(params, s).norm(), 1e-14);
  Accelerations acc;
  ASSERT_EQ(TorqueAccelerations(params, s, Vector3(0.01, -0.002, 0.003), &acc), Status::kOk);
  // d/dt of the residual along the motion must vanish: check by a small explicit step.
  const double h = 1e-6;
  State next = s;
  next.q += h * s.qd;
  next.qd += h * acc.qdd;
  EXPECT_NEAR(ConstraintResidual(params, next).norm() / h, 0.0, 1e-5);
}

TEST(Dynamics, ShapeFormAndTorqueFormAgreeThroughTheImpliedTorques) {
  Parameters params;
  State s = MovingState(0.1, 0.5);
  ASSERT_EQ(ProjectOntoConstraints(params, ProjectionMode::kGroupVelocities, &s), Status::kOk);
  ShapeSample shape;
  shape.value = s.q.tail<3>();
  shape.rate = s.qd.tail<3>();
  shape.accel = Vector3(-0.4, 1.2, 0.7);
  Accelerations from_shape, from_torque;
  ASSERT_EQ(ShapeAccelerations(params, s, shape, &from_shape), Status::kOk);
  const Vector3 torque = JointTorques(params, from_shape);
  ASSERT_EQ(TorqueAccelerations(params, s, torque, &from_torque), Status::kOk);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(from_torque.qdd[i], from_shape.qdd[i], 1e-10) << "coordinate " << i;
  EXPECT_NEAR(from_torque.lambda[0], from_shape.lambda[0], 1e-10);
  EXPECT_NEAR(from_torque.lambda[1], from_shape.lambda[1], 1e-10);
}

TEST(Dynamics, CrabMotionIsRegularAndTranslatesWithoutTurning) {
  Parameters params;
  const double phi = 0.4;  // phi_b = phi_f: both axles parallel, sin(phi_f - phi_b) = 0
  State s;
  s.q << 0.0, 0.0, 0.3, 0.0, phi, phi;
  s.qd.head<2>() = 0.8 * Vector2(std::cos(0.3 + phi), std::sin(0.3 + phi));  // rolling along the wheels
  ASSERT_LT(ConstraintResidual(params, s).norm(), 1e-15);
  ShapeSample held;
  held.value = s.q.tail<3>();
  Accelerations acc;
  ASSERT_EQ(ShapeAccelerations(params, s, held, &acc), Status::kOk);
  EXPECT_NEAR(acc.qdd[kX], 0.0, 1e-12);
  EXPECT_NEAR(acc.qdd[kY], 0.0, 1e-12);
  EXPECT_NEAR(acc.qdd[kTheta], 0.0, 1e-12);
  EXPECT_NEAR(acc.lambda[0], 0.0, 1e-12);
  // A rotor acceleration in crab motion cannot turn the board (sin(phi_f - phi_b) = 0 forbids yaw rate): the
  // axles take the reaction as a couple, l cos(phi) (lambda_f - lambda_b) = Jr psidd.
  held.accel = Vector3(1.0, 0.0, 0.0);
  ASSERT_EQ(ShapeAccelerations(params, s, held, &acc), Status::kOk);
  EXPECT_NEAR(acc.qdd[kTheta], 0.0, 1e-12);
  EXPECT_NEAR(acc.lambda[1], params.Jr / (2.0 * params.l * std::cos(phi)), 1e-10);
  EXPECT_NEAR(acc.lambda[0], -acc.lambda[1], 1e-10);
}

TEST(Dynamics, BothAxlesPerpendicularIsASingularStatus) {
  Parameters params;
  State s;
  s.q << 0.0, 0.0, 0.0, 0.0, M_PI / 2, -M_PI / 2;
  Accelerations acc;
  EXPECT_EQ(TorqueAccelerations(params, s, Vector3::Zero(), &acc), Status::kSingularConfiguration);
  // The shape held still at the singular angles: rate and acceleration zero (a `{}` for them would leave the
  // Eigen vectors unset, as csb/eigen_init.h explains).
  ShapeSample held;
  held.value = s.q.tail<3>();
  EXPECT_EQ(ShapeAccelerations(params, s, held, &acc), Status::kSingularConfiguration);
  EXPECT_EQ(ProjectOntoConstraints(params, ProjectionMode::kAllVelocities, &s), Status::kSingularConfiguration);
  // One axle perpendicular is regular.
  s.q[kPhiF] = 0.3;
  EXPECT_EQ(TorqueAccelerations(params, s, Vector3::Zero(), &acc), Status::kOk);
}

TEST(Dynamics, NonFiniteInputIsRejected) {
  Parameters params;
  State s = MovingState(0.1, 0.2);
  Accelerations acc;
  EXPECT_EQ(TorqueAccelerations(params, s, Vector3(NAN, 0, 0), &acc), Status::kNonFiniteInput);
  s.qd[kX] = INFINITY;
  EXPECT_EQ(TorqueAccelerations(params, s, Vector3::Zero(), &acc), Status::kNonFiniteInput);
}

TEST(Dynamics, KineticEnergyMatchesTheLagrangian) {
  Parameters params;
  const State s = MovingState(0.1, 0.2);
  const Vector6& v = s.qd;
  const double expected = 0.5 * params.m * (v[0] * v[0] + v[1] * v[1]) + 0.5 * params.J * v[2] * v[2] +
                          0.5 * params.Jr * std::pow(v[2] + v[3], 2) +
                          0.5 * params.Jw * (std::pow(v[2] + v[4], 2) + std::pow(v[2] + v[5], 2));
  EXPECT_NEAR(KineticEnergy(params, s), expected, 1e-15);
}

TEST(Dynamics, ProjectionNeverAddsKineticEnergy) {
  Parameters params;
  State s = MovingState(0.3, -0.1);
  const double before = KineticEnergy(params, s);
  ASSERT_EQ(ProjectOntoConstraints(params, ProjectionMode::kAllVelocities, &s), Status::kOk);
  EXPECT_LT(ConstraintResidual(params, s).norm(), 1e-14);
  EXPECT_LT(KineticEnergy(params, s), before);
}

TEST(Dynamics, InclinePullsTheBoardDownhill) {
  Parameters params;
  params.incline = 0.1;
  State s;  // at rest, board along world x (the slope direction), pads straight
  Accelerations acc;
  ASSERT_EQ(TorqueAccelerations(params, s, Vector3::Zero(), &acc), Status::kOk);
  EXPECT_NEAR(acc.qdd[kX], -params.g * std::sin(0.1), 1e-12);
  EXPECT_NEAR(acc.qdd[kY], 0.0, 1e-12);
}

// Board along heading 0.7 with the pads straight, rolling at v along its axis.
State StraightRoll(double v) {
  State s;
  s.q << 0.3, -0.2, 0.7, 0.0, 0.0, 0.0;
  s.qd << v * std::cos(0.7), v * std::sin(0.7), 0.0, 0.0, 0.0, 0.0;
  return s;
}

double AxialAcceleration(const State& s, const Accelerations& acc) {
  return acc.qdd[kX] * std::cos(s.q[kTheta]) + acc.qdd[kY] * std::sin(s.q[kTheta]);
}

TEST(Dynamics, RollingResistanceDeceleratesAStraightBoardAtCrrG) {
  Parameters params;
  params.rolling_resistance = 0.005;
  for (double v : {1.0, 0.2, -0.5}) {
    const State s = StraightRoll(v);
    Accelerations acc;
    ASSERT_EQ(TorqueAccelerations(params, s, Vector3::Zero(), &acc), Status::kOk);
    EXPECT_NEAR(AxialAcceleration(s, acc), -std::copysign(0.005 * 9.81, v), 1e-12) << v;
    EXPECT_NEAR(-acc.qdd[kX] * std::sin(0.7) + acc.qdd[kY] * std::cos(0.7), 0.0, 1e-12) << "no sideways push";
    EXPECT_NEAR(acc.qdd[kTheta], 0.0, 1e-12) << "no turn";
  }
  // Near rest the resistance fades as tanh(v / 5 mm/s); at rest there is none.
  const State slow = StraightRoll(0.005);
  Accelerations acc;
  ASSERT_EQ(TorqueAccelerations(params, slow, Vector3::Zero(), &acc), Status::kOk);
  EXPECT_NEAR(AxialAcceleration(slow, acc), -0.005 * 9.81 * std::tanh(1.0), 1e-12);
  ASSERT_EQ(TorqueAccelerations(params, StraightRoll(0.0), Vector3::Zero(), &acc), Status::kOk);
  EXPECT_EQ(acc.qdd.head<3>().norm(), 0.0);
}

TEST(Dynamics, RollingDampingAddsASpeedProportionalDeceleration) {
  Parameters params;
  params.rolling_resistance = 0.004;
  params.rolling_damping = 0.03;
  const State s = StraightRoll(0.8);
  Accelerations shape_acc;
  ASSERT_EQ(ShapeAccelerations(params, s, ShapeSample{}, &shape_acc), Status::kOk);
  EXPECT_NEAR(AxialAcceleration(s, shape_acc), -(0.004 * 9.81 + 0.03 * 0.8), 1e-12);
}

TEST(Dynamics, RollingResistanceOnAnInclineTakesTheNormalLoad) {
  Parameters params;
  params.incline = 0.2;
  params.rolling_resistance = 0.01;
  State s;  // board along world x, the slope's direction, rolling uphill at 0.5 m/s
  s.qd[kX] = 0.5;
  Accelerations acc;
  ASSERT_EQ(TorqueAccelerations(params, s, Vector3::Zero(), &acc), Status::kOk);
  EXPECT_NEAR(acc.qdd[kX], -9.81 * (std::sin(0.2) + 0.01 * std::cos(0.2)), 1e-12);
}

// Turned pads: the loss acts along each wheel, never across it, so the lateral multipliers are those of the
// lossless board decelerated by the same amount, and it takes power: qd . M (qdd_lossy - qdd_lossless) < 0.
TEST(Dynamics, RollingLossOnTurnedPadsOnlyTakesPower) {
  Parameters lossless, lossy = lossless;
  lossy.rolling_resistance = 0.01;
  lossy.rolling_damping = 0.05;
  State s = MovingState(0.3, -0.2);
  ASSERT_EQ(ProjectOntoConstraints(lossless, ProjectionMode::kAllVelocities, &s), Status::kOk);
  Accelerations a0, a1;
  ASSERT_EQ(TorqueAccelerations(lossless, s, Vector3(0.01, 0.002, -0.001), &a0), Status::kOk);
  ASSERT_EQ(TorqueAccelerations(lossy, s, Vector3(0.01, 0.002, -0.001), &a1), Status::kOk);
  const double power = lossless.m * s.qd.head<2>().dot((a1.qdd - a0.qdd).head<2>()) +
                       (lossless.J + lossless.Jr + 2 * lossless.Jw) * s.qd[kTheta] * (a1.qdd - a0.qdd)[kTheta] +
                       lossless.Jr * s.qd[kPsi] * (a1.qdd - a0.qdd)[kTheta] +
                       lossless.Jw * (s.qd[kPhiB] + s.qd[kPhiF]) * (a1.qdd - a0.qdd)[kTheta] +
                       lossless.Jr * (s.qd[kTheta] + s.qd[kPsi]) * (a1.qdd - a0.qdd)[kPsi] +
                       lossless.Jw * (s.qd[kTheta] + s.qd[kPhiB]) * (a1.qdd - a0.qdd)[kPhiB] +
                       lossless.Jw * (s.qd[kTheta] + s.qd[kPhiF]) * (a1.qdd - a0.qdd)[kPhiF];
  // The power of the two axle forces, each -(Crr N tanh(v/v0) + m b v / 2) v at its rolling speed v.
  double expected = 0.0;
  for (const auto& [offset, phi] : {std::pair{-lossless.l, s.q[kPhiB]}, std::pair{lossless.l, s.q[kPhiF]}}) {
    const double th = s.q[kTheta], thd = s.qd[kTheta];
    const double vx = s.qd[kX] - offset * std::sin(th) * thd, vy = s.qd[kY] + offset * std::cos(th) * thd;
    const double v = std::cos(th + phi) * vx + std::sin(th + phi) * vy;
    expected -= (0.01 * 0.5 * lossless.m * 9.81 * std::tanh(v / kRollingSmoothingSpeed) + 0.5 * lossless.m * 0.05 * v) * v;
  }
  EXPECT_LT(expected, -0.01);
  EXPECT_NEAR(power, expected, 1e-12);
  EXPECT_LT(ConstraintResidual(lossy, s).norm(), 1e-14);
}

}  // namespace
}  // namespace csb::snakeboard
