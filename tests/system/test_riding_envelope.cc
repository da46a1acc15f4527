// The riding envelope as a rider uses it: any speed up to 1 m/s from rest, braking, stopping, a speed profile,
// riding fast on a sinusoid and a circle, slopes up and down, a push while riding. Each case runs the real
// `scenario` runner (sim_bridge in lockstep with sensor noise, the real estimator, the controller) in its own
// network namespace and judges its metrics.json.
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "scenario_run.h"

#include "scenario_bounds.h"

namespace csb {
namespace {

double Max(const YAML::Node& list) {
  double m = -1e9;
  for (const auto& v : list) m = std::max(m, v.as<double>());
  return m;
}

void ExpectUpright(const ScenarioRun& r, double duration) {
  ASSERT_TRUE(r.metrics);
  EXPECT_FALSE(r.metrics["fell"].as<bool>()) << "fell at " << r.metrics["fall_time_s"].as<std::string>() << " s";
  EXPECT_NEAR(r.metrics["time"].as<double>(), duration, 0.02);
}

// Mean within 0.03 m/s of `speed` over the last 10 s, RMS error <= 0.05 m/s.
void ExpectHoldsSpeed(const ScenarioRun& r, double speed) {
  ASSERT_TRUE(r.metrics);
  EXPECT_NEAR(r.metrics["mean_speed_last_10s"].as<double>(), speed, 0.03);
  EXPECT_LE(r.metrics["speed_rms_error_last_10s"].as<double>(), 0.05);
}

// 30 s of the incline scenario at `slope` (rad, positive uphill), asked for `speed`: upright, speed held.
void ExpectHoldsSpeedOnSlope(const std::string& slope, double speed) {
  const ScenarioRun r =
      RunScenario("envelope", "incline", {"--slope=" + slope, "--speed", std::to_string(speed), "--duration", "30"});
  ExpectUpright(r, 30.0);
  ExpectHoldsSpeed(r, speed);
}

// From rest to 1 m/s: mean within 3 % of the command over the last 10 s of 40, RMS error <= 0.05 m/s.
TEST(RidingEnvelope, ReachesAndHoldsOneMetrePerSecondFromRest) {
  const ScenarioRun r = RunScenario("envelope", "velocity", {"--speed", "1.0", "--duration", "40"});
  ExpectUpright(r, 40.0);
  ExpectHoldsSpeed(r, 1.0);
}

// Rise to 90 % of 0.5 m/s in at most 10 s.
TEST(RidingEnvelope, RisesToHalfAMetrePerSecondWithinTenSeconds) {
  const ScenarioRun r = RunScenario("envelope", "velocity", {"--speed", "0.5", "--duration", "12"});
  ExpectUpright(r, 12.0);
  ASSERT_TRUE(r.metrics);
  ASSERT_FALSE(r.metrics["rise_time_s"].IsNull());
  EXPECT_GE(r.metrics["rise_time_s"].as<double>(), 0.0);
  EXPECT_LE(r.metrics["rise_time_s"].as<double>(), 10.0);
}

// Braking from 1 m/s to 0.3 m/s with the backward gait: settled within 0.05 m/s in 8 s.
TEST(RidingEnvelope, BrakesFromOneToPointThreeWithinEightSeconds) {
  const ScenarioRun r = RunScenario("envelope", "velocity",
      {"--initial-speed", "1.0", "--speed", "0.3", "--duration", "16"});
  ExpectUpright(r, 16.0);
  ASSERT_TRUE(r.metrics);
  ExpectEveryStepSettledWithin(r.metrics, 1, 8.0);
}

// A profile that speeds up, slows down and stops: every step settled within 8 s, at rest at the end.
TEST(RidingEnvelope, FollowsASpeedProfileToRest) {
  const ScenarioRun r = RunScenario("envelope", "velocity",
      {"--speed-profile", "0:0.3,10:0.8,20:0.4,30:0", "--duration", "40"});
  ExpectUpright(r, 40.0);
  ASSERT_TRUE(r.metrics);
  ExpectEveryStepSettledWithin(r.metrics, 4, 8.0);
}

// `stop`: 0.5 m/s, then desired speed 0 at 15 s: at rest (< 0.05 m/s) within 8 s and held there.
TEST(RidingEnvelope, StopComesToRestAndStays) {
  const ScenarioRun r = RunScenario("envelope", "stop", {});
  ExpectUpright(r, 30.0);
  ASSERT_TRUE(r.metrics);
  ASSERT_EQ(r.metrics["speed_steps"].size(), 2u);
  ExpectWithinBounds(r.metrics, "stop");  // bounds.yaml, stop: the step to 0 settled within 8 s
}

// The sinusoid from 1 m/s (the paper rides it at 0.8): with lean, upright and inside the friction cone.
TEST(RidingEnvelope, SinusoidFromOneMetrePerSecondWithLeanStaysInsideTheCone) {
  const ScenarioRun r = RunScenario("envelope", "sinusoid", {"--initial-speed", "1.0", "--speed", "1.0"});
  ExpectUpright(r, 20.0);
  ASSERT_TRUE(r.metrics);
  EXPECT_LT(Max(r.metrics["friction_ratio_max_true"]), r.metrics["friction_coefficient"].as<double>());
  EXPECT_EQ(r.metrics["slip_events"].as<int>(), 0);
}

// ... and without lean the feet reach the cone, before any fall.
TEST(RidingEnvelope, SinusoidFromOneMetrePerSecondWithoutLeanReachesTheCone) {
  const ScenarioRun r = RunScenario("envelope", "sinusoid", {"--initial-speed", "1.0", "--speed", "1.0", "--no-lean"});
  ASSERT_TRUE(r.metrics);
  EXPECT_GE(Max(r.metrics["friction_ratio_max_true"]), 0.98 * r.metrics["friction_coefficient"].as<double>());
  ASSERT_FALSE(r.metrics["friction_exceed_time_s"].IsNull());
  const double reached = r.metrics["friction_exceed_time_s"].as<double>();
  EXPECT_GE(reached, 0.0);
  if (r.metrics["fell"].as<bool>()) {
    EXPECT_LT(reached, r.metrics["fall_time_s"].as<double>());
  }
}

// The circle at 0.8 m/s: heading RMS error <= 0.1 rad after the turn starts.
TEST(RidingEnvelope, CircleAtPointEightHoldsTheHeading) {
  const ScenarioRun r = RunScenario("envelope", "circle", {"--speed", "0.8"});
  ExpectUpright(r, 40.0);
  ASSERT_TRUE(r.metrics);
  EXPECT_LE(r.metrics["heading_rms_error"].as<double>(), 0.1);
}

// One degree up at 0.3 m/s and down at 0.5 m/s (braking against the slope).
TEST(RidingEnvelope, HoldsPointThreeUpOneDegree) {
  ExpectHoldsSpeedOnSlope("0.0175", 0.3);
}

TEST(RidingEnvelope, HoldsPointFiveDownOneDegree) {
  ExpectHoldsSpeedOnSlope("-0.0175", 0.5);
}

// Inside the envelope: 0.3 m/s up 0.003 rad, 0.5 m/s down 0.006 rad, braking against the slope's pull (a rider that
// does not brake gains 0.06 m/s^2 there, 1.8 m/s in the run).
TEST(RidingEnvelope, HoldsPointThreeUpAGentleSlope) {
  ExpectHoldsSpeedOnSlope("0.003", 0.3);
}

TEST(RidingEnvelope, BrakesToPointFiveDownAGentleSlope) {
  ExpectHoldsSpeedOnSlope("-0.006", 0.5);
}

// A 10 N s push on the pelvis (Cassie's lateral, along the board) while riding at 0.5 m/s is ridden out.
TEST(RidingEnvelope, RidesOutAPushAtHalfAMetrePerSecond) {
  const ScenarioRun r = RunScenario("envelope", "velocity",
      {"--speed", "0.5", "--push", "12,0.1,100", "--duration", "30"});
  ExpectUpright(r, 30.0);
  ASSERT_TRUE(r.metrics);
  EXPECT_LE(r.metrics["speed_rms_error_last_10s"].as<double>(), 0.05);
}

}  // namespace
}  // namespace csb
