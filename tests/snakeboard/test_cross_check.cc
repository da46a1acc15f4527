// Independent check of the RK4 + multiplier solution: a reduced nonholonomic formulation without multipliers,
// integrated by an adaptive Dormand-Prince 5(4) scheme at tight tolerance.
//
// Away from the singular configuration the two constraints leave one admissible group velocity direction,
// the null vector of the constraint rows,
//   n = (l (cos(th+phi_b) cos phi_f + cos(th+phi_f) cos phi_b),
//        l (sin(th+phi_b) cos phi_f + sin(th+phi_f) cos phi_b),
//        sin(phi_f - phi_b)),
// so (xd, yd, thd) = sigma n. Projecting the group equations Mg gdd = F + A^T lambda on n removes the
// multipliers: (n' Mg n) sigmad = n' F - sigma n' Mg nd.
#include <array>
#include <cmath>
#include <utility>

#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>

#include "csb/snakeboard/simulation.h"

namespace csb::snakeboard {
namespace {

struct NullDirection {
  Vector3 n = Vector3::Zero(), rate = Vector3::Zero();
};

// n and its time derivative, given the heading, pad angles and their rates.
NullDirection Direction(double l, double th, double thd, double pb, double pbd, double pf, double pfd) {
  const double cb = std::cos(th + pb), sb = std::sin(th + pb), cf = std::cos(th + pf), sf = std::sin(th + pf);
  NullDirection d;
  d.n << l * (cb * std::cos(pf) + cf * std::cos(pb)), l * (sb * std::cos(pf) + sf * std::cos(pb)),
      std::sin(pf - pb);
  d.rate << l * (-sb * (thd + pbd) * std::cos(pf) - cb * std::sin(pf) * pfd - sf * (thd + pfd) * std::cos(pb) -
                 cf * std::sin(pb) * pbd),
      l * (cb * (thd + pbd) * std::cos(pf) - sb * std::sin(pf) * pfd + cf * (thd + pfd) * std::cos(pb) -
           sf * std::sin(pb) * pbd),
      std::cos(pf - pb) * (pfd - pbd);
  return d;
}

double SigmaRate(const Vector3& mass, const Vector3& force, const NullDirection& d, double sigma) {
  const Vector3 mn = mass.cwiseProduct(d.n);
  return (d.n.dot(force) - sigma * mn.dot(d.rate)) / mn.dot(d.n);
}

// The wheels' rolling losses as the generalized force sum_i J_i^T F_i, from each axle point's Jacobian
// J_i = d(x -+ l cos th, y -+ l sin th)/d(x, y, th) and F_i = -f_i e_i along its wheel, e_i = (cos, sin)(th + phi_i).
Vector3 RollingLossForce(const Parameters& p, double th, double pb, double pf, const Vector3& group_velocity) {
  Vector3 q = Vector3::Zero();
  for (const auto& [side, phi] : {std::pair{-1.0, pb}, std::pair{1.0, pf}}) {
    Eigen::Matrix<double, 2, 3> jacobian;
    jacobian << 1.0, 0.0, -side * p.l * std::sin(th), 0.0, 1.0, side * p.l * std::cos(th);
    const Eigen::Vector2d e(std::cos(th + phi), std::sin(th + phi));
    const double v = e.dot(jacobian * group_velocity);
    const double normal = 0.5 * p.m * p.g * std::cos(p.incline);
    const double f = p.rolling_resistance * normal * std::tanh(v / kRollingSmoothingSpeed) +
                     0.5 * p.m * p.rolling_damping * v;
    q += jacobian.transpose() * (-f * e);
  }
  return q;
}

using ShapeState = std::array<double, 4>;  // x, y, theta, sigma

struct ReducedShapeModel {
  Parameters p;
  SinusoidalGait gait;
  void operator()(const ShapeState& s, ShapeState& ds, double t) const {
    const ShapeSample shape = gait.Shape(t);
    const Vector3 mass(p.m, p.m, p.J + p.Jr + 2 * p.Jw);
    const NullDirection n0 = Direction(p.l, s[2], 0.0, shape.value[1], shape.rate[1], shape.value[2], shape.rate[2]);
    const double thd = s[3] * n0.n[2];
    const NullDirection d = Direction(p.l, s[2], thd, shape.value[1], shape.rate[1], shape.value[2], shape.rate[2]);
    const Vector3 force =
        Vector3(-p.m * p.g * std::sin(p.incline), 0.0,
                -(p.Jr * shape.accel[0] + p.Jw * (shape.accel[1] + shape.accel[2]))) +
        RollingLossForce(p, s[2], shape.value[1], shape.value[2], s[3] * d.n);
    for (int i = 0; i < 3; ++i) ds[i] = s[3] * d.n[i];
    ds[3] = SigmaRate(mass, force, d, s[3]);
  }
};

using TorqueState = std::array<double, 10>;  // x, y, theta, sigma, psi, phi_b, phi_f, psid, phi_bd, phi_fd

struct ReducedTorqueModel {
  Parameters p;
  SinusoidalGait gait;
  void operator()(const TorqueState& s, TorqueState& ds, double t) const {
    const Vector3 u = gait.Torque(t);
    const Vector3 mass(p.m, p.m, p.J);
    const double thd = s[3] * std::sin(s[6] - s[5]);
    const NullDirection d = Direction(p.l, s[2], thd, s[5], s[8], s[6], s[9]);
    const Vector3 force = Vector3(-p.m * p.g * std::sin(p.incline), 0.0, -u.sum()) +
                          RollingLossForce(p, s[2], s[5], s[6], s[3] * d.n);
    const double sigmad = SigmaRate(mass, force, d, s[3]);
    for (int i = 0; i < 3; ++i) ds[i] = s[3] * d.n[i];
    ds[3] = sigmad;
    const double thdd = sigmad * d.n[2] + s[3] * d.rate[2];
    for (int i = 0; i < 3; ++i) ds[4 + i] = s[7 + i];
    ds[7] = u[0] / p.Jr - thdd;
    ds[8] = u[1] / p.Jw - thdd;
    ds[9] = u[2] / p.Jw - thdd;
  }
};

template <typename StateT, typename Model>
StateT IntegrateAdaptive(const Model& model, StateT s, double duration) {
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_adaptive(odeint::make_controlled<odeint::runge_kutta_dopri5<StateT>>(1e-12, 1e-12), model, s,
                             0.0, duration, 1e-4);
  return s;
}

// The wheels' losses of the cross-checks' lossy cases: large enough to change the motion by centimetres.
Parameters Lossy(Parameters p) {
  p.rolling_resistance = 0.01;
  p.rolling_damping = 0.05;
  return p;
}

void CheckShapeDriven(const Parameters& params) {
  for (GaitPreset preset : {GaitPreset::kDriveLiterature, GaitPreset::kParking, GaitPreset::kRotate}) {
    SimulationConfig config;
    config.gait = PresetGait(preset);
    config.params = params;
    config.params.incline = 0.001;
    config.initial << 0.1, -0.2, 0.3, 0.2, 0.1, 0.0;
    config.duration = 12.0;
    const SimulationSummary rk4 = Simulate(config, {});
    ASSERT_EQ(rk4.status, Status::kOk) << rk4.message;

    // Same start: the projected initial velocity expressed as sigma.
    SimulationConfig at_start = config;
    at_start.duration = 0.0;
    const State s0 = Simulate(at_start, {}).final_state;
    const NullDirection d0 = Direction(config.params.l, s0.q[kTheta], 0, s0.q[kPhiB], 0, s0.q[kPhiF], 0);
    const double sigma0 = s0.qd.head<3>().dot(d0.n) / d0.n.squaredNorm();
    ASSERT_LT((sigma0 * d0.n - s0.qd.head<3>()).norm(), 1e-12);
    const ShapeState reduced = IntegrateAdaptive(ReducedShapeModel{config.params, config.gait},
                                                 ShapeState{s0.q[0], s0.q[1], s0.q[2], sigma0}, config.duration);
    const State& f = rk4.final_state;
    EXPECT_NEAR(f.q[kX], reduced[0], 1e-7) << GaitPresetName(preset);
    EXPECT_NEAR(f.q[kY], reduced[1], 1e-7) << GaitPresetName(preset);
    EXPECT_NEAR(f.q[kTheta], reduced[2], 1e-7) << GaitPresetName(preset);
    const NullDirection df = Direction(config.params.l, f.q[kTheta], 0, f.q[kPhiB], 0, f.q[kPhiF], 0);
    EXPECT_NEAR(f.qd[kX], reduced[3] * df.n[0], 1e-7);
    EXPECT_NEAR(f.qd[kY], reduced[3] * df.n[1], 1e-7);
  }
}

TEST(CrossCheck, ShapeDrivenRk4AgreesWithTheReducedFormulation) { CheckShapeDriven(Parameters{}); }

TEST(CrossCheck, ShapeDrivenRk4WithRollingLossesAgreesWithTheReducedFormulation) {
  CheckShapeDriven(Lossy(Parameters{}));
  // The losses matter: the literature drive gait ends elsewhere than without them.
  SimulationConfig config;
  config.gait = PresetGait(GaitPreset::kDriveLiterature);
  config.duration = 12.0;
  const SimulationSummary lossless = Simulate(config, {});
  config.params = Lossy(config.params);
  const SimulationSummary lossy = Simulate(config, {});
  EXPECT_GT((lossless.displacement - lossy.displacement).norm(), 0.05);
}

void CheckTorqueDriven(const Parameters& params) {
  SimulationConfig config;
  config.params = params;
  config.mode = InputMode::kTorque;
  // Cosine torques: zero-mean joint rates, so the pads stay well away from pi/2.
  config.gait.inputs = {Sinusoid{0.01, 1.0, M_PI / 2, 0.0}, Sinusoid{0.0003, 1.0, M_PI / 2, 0.0},
                        Sinusoid{-0.0003, 1.0, M_PI / 2, 0.0}};
  config.initial << 0.0, 0.0, 0.2, 0.3, 0.0, 0.0;
  config.duration = 10.0;
  const SimulationSummary rk4 = Simulate(config, {});
  ASSERT_EQ(rk4.status, Status::kOk) << rk4.message;

  SimulationConfig at_start = config;
  at_start.duration = 0.0;
  const State s0 = Simulate(at_start, {}).final_state;
  const NullDirection d0 = Direction(config.params.l, s0.q[kTheta], 0, s0.q[kPhiB], 0, s0.q[kPhiF], 0);
  const double sigma0 = s0.qd.head<3>().dot(d0.n) / d0.n.squaredNorm();
  TorqueState start{s0.q[0], s0.q[1], s0.q[2], sigma0, s0.q[3], s0.q[4], s0.q[5], s0.qd[3], s0.qd[4], s0.qd[5]};
  const TorqueState reduced = IntegrateAdaptive(ReducedTorqueModel{config.params, config.gait}, start,
                                                config.duration);
  const State& f = rk4.final_state;
  ASSERT_GT(std::abs(f.q[kPhiB]) + std::abs(f.q[kPhiF]), 0.05);  // the pads really moved
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.q[i], reduced[i], 1e-7) << "coordinate " << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.q[3 + i], reduced[4 + i], 1e-7) << "shape " << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.qd[3 + i], reduced[7 + i], 1e-6) << "shape rate " << i;
}

TEST(CrossCheck, TorqueDrivenRk4AgreesWithTheReducedFormulation) { CheckTorqueDriven(Parameters{}); }

TEST(CrossCheck, TorqueDrivenRk4WithRollingLossesAgreesWithTheReducedFormulation) {
  CheckTorqueDriven(Lossy(Parameters{}));
}

// A board coasting straight from 1 m/s with Crr 0.005 decelerates at Crr g = 0.049 m/s^2 (the rolling damping
// left at 0), checked against the reduced formulation and the closed form u0 - Crr g t: 0.5095 m/s at 10 s.
TEST(CrossCheck, StraightCoastDeceleratesAtCrrG) {
  SimulationConfig config;
  config.gait.inputs = {Sinusoid{0.0, 1.0, 0.0, 0.0}, Sinusoid{0.0, 1.0, 0.0, 0.0}, Sinusoid{0.0, 1.0, 0.0, 0.0}};
  config.params.rolling_resistance = 0.005;
  config.initial << 0.0, 0.0, 0.4, std::cos(0.4), std::sin(0.4), 0.0;
  config.duration = 10.0;
  const SimulationSummary rk4 = Simulate(config, {});
  ASSERT_EQ(rk4.status, Status::kOk) << rk4.message;
  const double speed = rk4.final_state.qd[kX] * std::cos(0.4) + rk4.final_state.qd[kY] * std::sin(0.4);
  const double sigma0 = 1.0 / (2 * config.params.l);  // n = (2 l cos th, 2 l sin th, 0) with the pads straight
  const ShapeState reduced = IntegrateAdaptive(ReducedShapeModel{config.params, config.gait},
                                               ShapeState{0.0, 0.0, 0.4, sigma0}, config.duration);
  EXPECT_NEAR(speed, reduced[3] * 2 * config.params.l, 1e-9);
  EXPECT_NEAR(speed, 1.0 - 0.005 * 9.81 * 10.0, 1e-9);
}

}  // namespace
}  // namespace csb::snakeboard
