// Acceptance tests of the whole stack: each runs the real `scenario` runner, which starts sim_bridge (lockstep,
// sensor noise on), the estimator and the controller as separate processes over LCM, and checks its metrics.json.
// Every case runs in its own private network namespace (see CMakeLists.txt).
//
// Each figure is asserted on data that must be present (a figure whose message never came is null in the report
// and fails here), and each bound sits at about 2-3x the value measured in lockstep (the measured value is in the
// comment) unless a physical limit is the claim (the friction cone). The peaks and counts are taken on every
// 0.5 ms tick; after a fall, the top-level figures stop at the fall time (docs/tools.md, "metrics.json").
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/process/child_process.h>

#include "scenario_bounds.h"
#include "temp_path.h"

namespace csb {
namespace {

// Runs the scenario and returns its metrics; the runner's exit code must say how the run ended (0 upright,
// 1 fell). CSB_TEST_CONTROLLER_CONFIG, when set, runs every case with that controller config instead: how these
// tests are shown to fail against a broken controller (docs/tools.md, "Acceptance tests").
YAML::Node RunScenario(const std::string& name, const std::vector<std::string>& extra = {}) {
  const std::string out = csb::test::TempPath("scenario_" + name);
  std::vector<std::string> argv = {CSB_SCENARIO, name, "--out", out, "--overwrite", "--no-plots", "--no-log",
                                   "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  if (const char* config = std::getenv("CSB_TEST_CONTROLLER_CONFIG"))
    argv.insert(argv.end(), {"--controller-config", config});
  process::ChildProcess runner(argv, out + ".log");
  const int rc = runner.Wait(900);
  const std::string logs = process::ReadFile(out + ".log") + process::ReadFile(out + "/sim_bridge.log") +
                           process::ReadFile(out + "/controller.log") + process::ReadFile(out + "/estimator.log");
  EXPECT_TRUE(rc == 0 || rc == 1) << "exit " << rc << "\n" << logs;
  if (rc != 0 && rc != 1) return YAML::Node();
  const YAML::Node m = YAML::LoadFile(out + "/metrics.json");
  EXPECT_EQ(rc, m["fell"].as<bool>() ? 1 : 0) << "the exit code says how the run ended";
  return m;
}

double Max(const YAML::Node& list) {
  double m = -1e9;
  for (const auto& v : list) m = std::max(m, v.as<double>());  // a null (never loaded) point throws: fails
  return m;
}

// The figures below were taken on the controller's commands and debug output of the run's steps. In lockstep the
// controller answers every step; the runner hears them over UDP and, on a heavily loaded machine, can miss a few
// (6 % at a realtime factor of 0.09), so 90 % must be present.
void ExpectEveryStepAnswered(const YAML::Node& m) {
  const double steps = m["simulated_steps"].as<double>();
  EXPECT_GT(steps, 0.0);
  EXPECT_GE(m["commands"].as<double>(), 0.9 * steps);
  EXPECT_GE(m["debug_messages"].as<double>(), 0.9 * steps);
  EXPECT_EQ(m["qp_failures"].as<int>(), 0);
}

// Standing on the board for 20 s with the real estimator: upright, the board held, the feet inside the cone.
TEST(System, StandsOnTheBoardFor20Seconds) {
  const YAML::Node m = RunScenario("stand");
  ASSERT_TRUE(m);
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 20.0, 0.02);
  ExpectEveryStepAnswered(m);
  EXPECT_EQ(m["qp_fallbacks"].as<int>(), 0);                   // measured 0
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.05);  // measured 0.028 m
  EXPECT_LT(m["board_displacement_max"].as<double>(), 0.003);  // measured 0.0012 m
  // The feet hold the pads: no point at the cone, none unloaded.
  EXPECT_LT(Max(m["friction_ratio_max_true"]), 0.98 * m["friction_coefficient"].as<double>());  // measured 0.45
  EXPECT_EQ(m["slip_events"].as<int>(), 0);
  EXPECT_GT(m["normal_force_min_true"].as<double>(), 25.0);   // measured 57 N
  EXPECT_LT(m["torque_limit_ratio_max"].as<double>(), 0.5);   // measured 0.21
}

// A 10 N s lateral push on the pelvis at 10 s: Cassie recovers and stays on the board.
TEST(System, RecoversFromALateralPush) {
  const YAML::Node m = RunScenario("push");
  ASSERT_TRUE(m);
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 20.0, 0.02);
  ExpectEveryStepAnswered(m);
  EXPECT_GT(m["board_displacement_max"].as<double>(), 0.2);     // measured 0.68 m: the push reached the board
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.06);   // measured 0.029 m
  // Measured 0.024 s in 6 episodes within 75 ms of the push, on the scene's elliptic cones; the pyramidal cone gave
  // 0.0025-0.0075 s, but its section cuts diagonal pushes to 0.71 mu, where a foot slid unseen by the 0.98 mu figure
  // (docs/controller.md, "The simulated foot-pad contact"). A push that the feet must hold for long fails this.
  EXPECT_LT(m["slip_time_s"].as<double>(), 0.04);
  EXPECT_LT(m["torque_limit_ratio_max"].as<double>(), 0.8);     // measured 0.38
}

// Velocity tracking from rest (paper Fig. 5): 0.5 m/s held over the last 10 s of 30 s.
TEST(System, VelocityTrackingFromRest) {
  const YAML::Node m = RunScenario("velocity");
  ASSERT_TRUE(m);
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 30.0, 0.02);
  ExpectEveryStepAnswered(m);
  EXPECT_NEAR(m["speed_window_start_s"].as<double>(), 20.0, 0.02);  // the window is the run's last 10 s
  // Measured before the riding rewrite / with it (the controller of the next landing): rise 16.5 / 7.7 s,
  // RMS 0.017 / 0.015 m/s, mean 0.486 / 0.485 m/s, drift 0.075 / 0.104 m. The bounds (tools/scenario/bounds.yaml,
  // velocity, also the campaigns'): the rise before the judged window, RMS below 0.04 m/s, the mean within 0.05 of
  // 0.5 m/s, the drift below 0.25 m.
  ExpectWithinBounds(m, "velocity");
}

// Circle (paper Fig. 6): 15 s straight, then theta_d = 0.2 (t - 15) + pi/2.
TEST(System, CircleHoldsTheHeading) {
  const YAML::Node m = RunScenario("circle");
  ASSERT_TRUE(m);
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 40.0, 0.02);
  ExpectEveryStepAnswered(m);
  // bounds.yaml, circle: heading RMS error below 0.08 rad (measured 0.039 before the rewrite, 0.025 with it)
  ExpectWithinBounds(m, "circle");
}

// Sinusoidal path from 0.8 m/s (paper Fig. 8): with lean, Cassie stays up and the feet's friction ratio stays
// below the cone throughout (on every tick, all four points).
TEST(System, SinusoidWithLeanStaysInsideTheFrictionCone) {
  const YAML::Node m = RunScenario("sinusoid");
  ASSERT_TRUE(m);
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 20.0, 0.02);
  ExpectEveryStepAnswered(m);
  EXPECT_LT(Max(m["friction_ratio_max_true"]), 0.98 * m["friction_coefficient"].as<double>());  // measured 0.45
  EXPECT_EQ(m["slip_events"].as<int>(), 0);                   // measured 0
  EXPECT_LT(m["heading_rms_error"].as<double>(), 0.2);         // measured 0.089 rad: it follows the sinusoid
}

// ... and without lean the feet reach the friction cone and slide while Cassie is still up: the slip comes first,
// the fall (if any) after it. The simulated foot-pad friction is the same mu, so the ratio stops at the cone
// (0.98 mu counts) instead of passing it. The top-level figures stop at the fall; what came after is apart.
TEST(System, SinusoidWithoutLeanExceedsTheFrictionCone) {
  const YAML::Node m = RunScenario("sinusoid", {"--no-lean"});
  ASSERT_TRUE(m);
  const double mu = m["friction_coefficient"].as<double>();
  EXPECT_GE(Max(m["friction_ratio_max_true"]), 0.98 * mu);  // measured 1.02 mu
  EXPECT_GT(m["slip_events"].as<int>(), 0);                  // measured 8 episodes (17 ms), no fall
  ASSERT_FALSE(m["friction_exceed_time_s"].IsNull()) << "the feet never reached the cone before the fall";
  const double first_slip = m["friction_exceed_time_s"].as<double>();  // measured 0.09 s, as the turn starts
  if (m["fell"].as<bool>()) {
    // The slip leads the fall by far more than a collapse takes (an earlier controller: first slip 0.09 s, fall
    // 1.51 s); a controller that lets Cassie collapse (zero torque: fall at 0.26 s) slides its feet only as it
    // falls, and that is in after_fall.
    EXPECT_LT(first_slip, m["fall_time_s"].as<double>() - 0.5);
    EXPECT_FALSE(m["after_fall"].IsNull());
  } else {
    EXPECT_TRUE(m["after_fall"].IsNull());
  }
}

// Obstacle avoidance (paper Fig. 9): both 0.2 m spheres passed with positive clearance, from 0.2 m/s.
TEST(System, ObstaclesArePassedWithClearance) {
  const YAML::Node m = RunScenario("obstacles");
  ASSERT_TRUE(m);
  EXPECT_FALSE(m["fell"].as<bool>());
  ExpectEveryStepAnswered(m);
  ASSERT_EQ(m["min_obstacle_clearance"].size(), 2u);
  for (const auto& c : m["min_obstacle_clearance"]) EXPECT_GT(c.as<double>(), 0.0);  // measured 0.06, 0.095 m
  EXPECT_TRUE(m["obstacles_passed"].as<bool>());
  EXPECT_LT(m["path_error_rms"].as<double>(), 0.1);  // measured 0.030 m (0.049 m before the riding rewrite)
}

}  // namespace
}  // namespace csb
