#include "csb/snakeboard/turning.h"

#include <cmath>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "csb/snakeboard/simulation.h"
#include "test_util.h"

namespace csb::snakeboard {
namespace {

struct Circle {
  Vector2 centre = Vector2::Zero();
  double radius;
};

// Least-squares circle through points (algebraic fit: x^2 + y^2 + D x + E y + F = 0).
Circle FitCircle(const std::vector<Vector2>& points) {
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    a.row(i) << points[i].x(), points[i].y(), 1.0;
    b[i] = -points[i].squaredNorm();
  }
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  const Vector2 centre(-def[0] / 2, -def[1] / 2);
  return {centre, std::sqrt(centre.squaredNorm() - def[2])};
}

struct SteadyTurn {
  Circle circle;
  double slip_angle;     // measured: velocity direction relative to the board axis
  double turn_rate;      // thd
  Vector2 position = Vector2::Zero(), velocity = Vector2::Zero();
  double theta;
};

// Holds the pads at (phi_b, phi_f), starts rolling with forward speed `speed` and records the centre's path.
SteadyTurn RunFixedSteering(double phi_b, double phi_f, double speed) {
  SimulationConfig config;
  config.gait = test::ConstantShape(0.0, phi_b, phi_f);
  config.initial << 0.0, 0.0, 0.5, speed * std::cos(0.5), speed * std::sin(0.5), 0.0;
  config.duration = 8.0;
  config.output_period = 0.05;
  std::vector<Vector2> path;
  SteadyTurn turn{};
  Simulate(config, [&](const Sample& s) {
    path.push_back(s.state.q.head<2>());
    const double th = s.state.q[kTheta];
    const Vector2 v = s.state.qd.head<2>();
    turn.slip_angle = std::atan2(-std::sin(th) * v.x() + std::cos(th) * v.y(),
                                 std::cos(th) * v.x() + std::sin(th) * v.y());
    turn.turn_rate = s.state.qd[kTheta];
    turn.position = s.state.q.head<2>();
    turn.velocity = v;
    turn.theta = th;
  });
  turn.circle = FitCircle(path);
  return turn;
}

TEST(Turning, FixedSteeringFollowsTheCircleOfEqs21And22) {
  Parameters params;
  for (const auto& [phi_b, phi_f] : {std::pair{-0.2, 0.3}, std::pair{0.1, 0.4}, std::pair{0.35, -0.15}}) {
    const TurnGeometry predicted = Turn(phi_b, phi_f, params.l);
    ASSERT_TRUE(predicted.valid);
    // The paper's tangent form, for comparison.
    const double omega = std::atan((std::tan(phi_b) + std::tan(phi_f)) / 2);
    const double radius = 2 * params.l / ((std::tan(phi_f) - std::tan(phi_b)) * std::cos(omega));
    EXPECT_NEAR(predicted.slip_angle, omega, 1e-12);
    EXPECT_NEAR(predicted.curvature, 1.0 / radius, 1e-12);

    const SteadyTurn run = RunFixedSteering(phi_b, phi_f, 0.8);
    EXPECT_NEAR(run.circle.radius, std::abs(radius), 1e-6 * std::abs(radius)) << phi_b << ", " << phi_f;
    EXPECT_NEAR(run.slip_angle, omega, 1e-9);
    // Counter-clockwise (thd > 0) exactly when kappa > 0 for forward rolling.
    EXPECT_GT(run.turn_rate * predicted.curvature, 0.0);
  }
}

TEST(Turning, StraightRunningHasZeroCurvature) {
  const TurnGeometry straight = Turn(0.0, 0.0, 0.2);
  EXPECT_TRUE(straight.valid);
  EXPECT_EQ(straight.curvature, 0.0);
  EXPECT_EQ(LeanAngle(3.0, straight.curvature, 9.81), 0.0);
  const TurnGeometry crab = Turn(0.3, 0.3, 0.2);  // crab motion: straight, at slip angle phi
  EXPECT_NEAR(crab.curvature, 0.0, 1e-15);
  EXPECT_NEAR(crab.slip_angle, 0.3, 1e-12);
}

TEST(Turning, SingularSteeringIsReportedInvalid) {
  EXPECT_FALSE(Turn(M_PI / 2, -M_PI / 2, 0.2).valid);
  EXPECT_TRUE(Turn(M_PI / 2, 0.0, 0.2).valid);  // one axle across the board: turning about the other
}

TEST(Turning, LeanAngleMatchesEq23) {
  EXPECT_NEAR(LeanAngle(2.0, 1.0 / 1.5, 9.81), std::atan(4.0 / (9.81 * 1.5)), 1e-12);
  EXPECT_NEAR(LeanAngle(2.0, -1.0 / 1.5, 9.81), -std::atan(4.0 / (9.81 * 1.5)), 1e-12);
}

// The lean, applied along LeanDirection, must tilt the rider towards the centre of the circle the board is on,
// for left and right turns and for rolling backwards.
TEST(Turning, LeanPointsToTheInsideOfTheTurn) {
  Parameters params;
  for (const auto& [phi_b, phi_f, speed] :
       {std::tuple{-0.2, 0.3, 0.8}, std::tuple{0.25, -0.3, 0.8}, std::tuple{-0.2, 0.3, -0.8}}) {
    const SteadyTurn run = RunFixedSteering(phi_b, phi_f, speed);
    const TurnGeometry turn = Turn(phi_b, phi_f, params.l);
    const double lean = LeanAngle(run.velocity.norm(), turn.curvature, params.g);
    const Vector3 com = LeanComOffset(lean, run.theta, turn.slip_angle, 0.8);
    const Vector2 to_centre = (run.circle.centre - run.position).normalized();
    EXPECT_GT(com.head<2>().normalized().dot(to_centre), 0.999) << phi_b << ", " << phi_f << ", " << speed;
    EXPECT_NEAR(com.norm(), 0.8, 1e-12);
    EXPECT_NEAR(std::abs(std::atan2(com.head<2>().norm(), com.z())), std::atan(run.velocity.squaredNorm() *
                std::abs(turn.curvature) / params.g), 1e-3);
  }
}

}  // namespace
}  // namespace csb::snakeboard
