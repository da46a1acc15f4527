// The second configuration of the lossy board: the feet held to the pads by bindings of 600 N (sim_bridge
// --bindings, models/bindings.xml) and the controller told (controller --bindings: the config's bindings limits).
// Each case runs the real `scenario` runner (sim_bridge in lockstep with sensor noise, the real estimator, the
// controller) in its own network namespace on a seed other than the tuning runs' 1, and judges its metrics.json.
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "scenario_run.h"

namespace csb {
namespace {

constexpr char kStrength[] = "600";  // N: about twice Cassie's weight

void ExpectUprightAndBound(const ScenarioRun& r, double duration) {
  ASSERT_TRUE(r.metrics);
  EXPECT_FALSE(r.metrics["fell"].as<bool>()) << "fell at " << r.metrics["fall_time_s"].as<std::string>() << " s";
  EXPECT_NEAR(r.metrics["time"].as<double>(), duration, 0.02);
  EXPECT_DOUBLE_EQ(r.metrics["bindings"].as<double>(), 600.0);
  EXPECT_DOUBLE_EQ(r.metrics["rolling_resistance"].as<double>(), 0.005);
  const YAML::Node releases = r.metrics["process_counters"]["sim_bridge"]["binding_releases"];
  ASSERT_TRUE(releases.IsDefined()) << "sim_bridge reports no binding_releases";
  EXPECT_EQ(releases.as<int>(), 0) << "a binding broke";
}

// Held from rest: rise to 90 % within 8 s, the mean of the last 10 s within 3 % of the command.
void ExpectHeldFromRest(double speed, double duration, const std::string& seed) {
  const ScenarioRun r = RunScenario("bindings", "velocity",
                                    {"--speed", std::to_string(speed), "--duration", std::to_string(duration),
                                     "--seed", seed, "--bindings", kStrength});
  ExpectUprightAndBound(r, duration);
  ASSERT_FALSE(r.metrics["rise_time_s"].IsNull()) << "never reached 90 % of " << speed;
  EXPECT_LE(r.metrics["rise_time_s"].as<double>(), 8.0);
  ASSERT_FALSE(r.metrics["mean_speed_last_10s"].IsNull());
  EXPECT_NEAR(r.metrics["mean_speed_last_10s"].as<double>(), speed, 0.03 * speed);
}

TEST(Bindings, HoldsHalfAMetrePerSecondFromRest) { ExpectHeldFromRest(0.5, 20.0, "3"); }
TEST(Bindings, HoldsPointEightFromRest) { ExpectHeldFromRest(0.8, 30.0, "4"); }
TEST(Bindings, HoldsOneMetrePerSecondFromRest) { ExpectHeldFromRest(1.0, 30.0, "5"); }

}  // namespace
}  // namespace csb
