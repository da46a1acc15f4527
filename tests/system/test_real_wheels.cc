// The rider's authority on a board with real wheels' losses (the scenes' default rolling resistance, Crr 0.005,
// unless a case says otherwise): rising from rest, holding speeds from 0.2 to 1 m/s, braking, stopping, one degree
// up and down, a shove along the board, a board twice as lossy. Each case runs the real `scenario` runner (sim_bridge
// in lockstep with sensor noise, the real estimator, the controller) in its own network namespace, on seeds other
// than the tuning runs' 1, and judges its metrics.json.
//
// Built twice: test_real_wheels with the paper's friction contact, and test_real_wheels_bound, the second
// configuration, with the feet held to the pads by bindings of CSB_BINDING_STRENGTH newtons and the controller told
// (scenario --bindings N).
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "scenario_run.h"
#include "timeseries_csv.h"

#ifndef CSB_BINDING_STRENGTH
#define CSB_BINDING_STRENGTH 0
#endif

namespace csb {
namespace {

constexpr int kBindingStrength = CSB_BINDING_STRENGTH;  // N per foot; 0: the friction contact

// A run of the configuration under test.
ScenarioRun RunOnBoard(const std::string& name, std::vector<std::string> flags) {
  if (kBindingStrength > 0) flags.insert(flags.end(), {"--bindings", std::to_string(kBindingStrength)});
  return RunScenario(kBindingStrength > 0 ? "bindings" : "wheels", name, flags);
}

void ExpectUprightOnALossyBoard(const ScenarioRun& r, double duration, double crr = 0.005) {
  ASSERT_TRUE(r.metrics);
  EXPECT_FALSE(r.metrics["fell"].as<bool>()) << "fell at " << r.metrics["fall_time_s"].as<std::string>() << " s";
  EXPECT_NEAR(r.metrics["time"].as<double>(), duration, 0.02);
  EXPECT_DOUBLE_EQ(r.metrics["rolling_resistance"].as<double>(), crr);
  EXPECT_DOUBLE_EQ(r.metrics["bindings"].as<double>(), kBindingStrength);
  if (kBindingStrength > 0) {
    const YAML::Node releases = r.metrics["process_counters"]["sim_bridge"]["binding_releases"];
    ASSERT_TRUE(releases.IsDefined()) << "sim_bridge reports no binding_releases";
    EXPECT_EQ(releases.as<int>(), 0) << "a binding broke";
  }
}

// The mean of the last 10 s within `tolerance` (m/s) of `speed`.
void ExpectMeanSpeed(const ScenarioRun& r, double speed, double tolerance) {
  ASSERT_TRUE(r.metrics);
  ASSERT_FALSE(r.metrics["mean_speed_last_10s"].IsNull());
  EXPECT_NEAR(r.metrics["mean_speed_last_10s"].as<double>(), speed, tolerance);
}

// From rest to 90 % of 0.5 m/s within 8 s.
TEST(RealWheels, RisesFromRestToNinetyPercentOfHalfAMetrePerSecondWithinEightSeconds) {
  const ScenarioRun r = RunOnBoard("velocity", {"--speed", "0.5", "--duration", "10", "--seed", "3"});
  ExpectUprightOnALossyBoard(r, 10.0);
  ASSERT_FALSE(r.metrics["rise_time_s"].IsNull()) << "never reached 0.45 m/s";
  EXPECT_LE(r.metrics["rise_time_s"].as<double>(), 8.0);
}

// Held from rest: the mean of the last 10 s within 3 % of the command.
void ExpectHeldFromRest(double speed, double duration, const std::string& seed) {
  const ScenarioRun r = RunOnBoard(
      "velocity", {"--speed", std::to_string(speed), "--duration", std::to_string(duration), "--seed", seed});
  ExpectUprightOnALossyBoard(r, duration);
  ExpectMeanSpeed(r, speed, 0.03 * speed);
}

TEST(RealWheels, HoldsPointTwoFromRest) { ExpectHeldFromRest(0.2, 30.0, "4"); }
TEST(RealWheels, HoldsHalfAMetrePerSecondFromRest) { ExpectHeldFromRest(0.5, 30.0, "5"); }
TEST(RealWheels, HoldsPointEightFromRest) { ExpectHeldFromRest(0.8, 35.0, "6"); }
TEST(RealWheels, HoldsOneMetrePerSecondFromRest) { ExpectHeldFromRest(1.0, 40.0, "7"); }

// Braking from 1 m/s to 0.3 m/s: settled within 6 s.
TEST(RealWheels, BrakesFromOneToPointThreeWithinSixSeconds) {
  const ScenarioRun r =
      RunOnBoard("velocity",
          {"--initial-speed", "1.0", "--speed", "0.3", "--duration", "10", "--seed", "8"});
  ExpectUprightOnALossyBoard(r, 10.0);
  ExpectEveryStepSettledWithin(r.metrics, 1, 6.0);
}

// A stop from 0.8 m/s: below 0.05 m/s within 6 s, and staying there.
TEST(RealWheels, StopsFromPointEightWithinSixSeconds) {
  const ScenarioRun r =
      RunOnBoard("velocity", {"--initial-speed", "0.8", "--speed", "0", "--duration", "10", "--seed", "9"});
  ExpectUprightOnALossyBoard(r, 10.0);
  ExpectEveryStepSettledWithin(r.metrics, 1, 6.0);
}

// One degree (0.0175 rad) up at 0.3 m/s and down at 0.5 m/s: the speed held within 0.05 m/s.
TEST(RealWheels, HoldsPointThreeUpOneDegree) {
  const ScenarioRun r = RunOnBoard("incline",
      {"--slope=0.0175", "--speed", "0.3", "--duration", "30", "--seed", "10"});
  ExpectUprightOnALossyBoard(r, 30.0);
  ExpectMeanSpeed(r, 0.3, 0.05);
}

TEST(RealWheels, HoldsPointFiveDownOneDegree) {
  const ScenarioRun r =
      RunOnBoard("incline", {"--slope=-0.0175", "--speed", "0.5", "--duration", "30", "--seed", "11"});
  ExpectUprightOnALossyBoard(r, 30.0);
  ExpectMeanSpeed(r, 0.5, 0.05);
}

// The first time from `from` (s) after which the true speed of the report's time series stays within `band` of
// `speed` to the end of the run; negative when it never does.
double SettledFrom(const std::string& report, double from, double speed, double band) {
  auto columns = ReadColumns(report + "/timeseries.csv");
  const std::vector<std::string>& ts = columns["t"];
  const std::vector<std::string>& vs = columns["speed"];
  EXPECT_FALSE(vs.empty()) << "no speed column";
  double settled = -1.0, last = -1.0;
  for (size_t i = 0; i < ts.size() && i < vs.size(); ++i) {
    if (ts[i] == "?" || vs[i] == "?") continue;  // a short row
    const double t = std::stod(ts[i]), v = std::stod(vs[i]);
    last = t;
    if (t < from) continue;
    if (std::fabs(v - speed) > band) settled = -1.0;
    else if (settled < 0) settled = t;
  }
  EXPECT_GT(last, from) << "the time series ends before " << from << " s";
  return settled;
}

// A 12 N s shove along the board (120 N for 0.1 s on the pelvis, forward) at 0.6 m/s: back within 0.05 m/s in 5 s.
TEST(RealWheels, ShoveAlongTheBoardIsTakenOutWithinFiveSeconds) {
  const ScenarioRun r = RunOnBoard("velocity",
      {"--initial-speed", "0.6", "--speed", "0.6", "--push", "10,0.1,120",
                                                 "--duration", "20", "--seed", "12"});
  ExpectUprightOnALossyBoard(r, 20.0);
  ASSERT_TRUE(r.metrics);
  const double settled = SettledFrom(r.out, 10.0, 0.6, 0.05);
  ASSERT_GE(settled, 0.0) << "never back within 0.05 m/s of 0.6 after the shove";
  EXPECT_GT(settled, 10.2) << "the shove (0.33 m/s on the rider and board) did not take the speed out of the band";
  EXPECT_LE(settled - 10.0, 5.0);
}

// Twice the default loss (Crr 0.01): 0.5 m/s still held from rest.
TEST(RealWheels, HoldsHalfAMetrePerSecondAtTwiceTheRollingResistance) {
  const ScenarioRun r =
      RunOnBoard("velocity", {"--speed", "0.5", "--duration", "30", "--rolling-resistance", "0.01", "--seed", "13"});
  ExpectUprightOnALossyBoard(r, 30.0, 0.01);
  ExpectMeanSpeed(r, 0.5, 0.03 * 0.5);
}

}  // namespace
}  // namespace csb
