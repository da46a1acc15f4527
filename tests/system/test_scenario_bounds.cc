// The bounds table the system tests and the campaigns share (tools/scenario/bounds.yaml), read by the tests' checker
// (scenario_bounds.h): a run inside every bound passes, each broken or missing figure is a failure naming its key.
#include "scenario_bounds.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace csb {
namespace {

YAML::Node StopRun(const char* settle) {
  return YAML::Load(std::string("{fell: false, qp_failures: 0, speed_steps: [{desired: 0.5, settle_time_s: 3}, "
                                "{desired: 0, settle_time_s: ") + settle + "}]}");
}

TEST(ScenarioBounds, AStopThatSettlesInTimePasses) { ExpectWithinBounds(StopRun("6.5"), "stop"); }

TEST(ScenarioBounds, ALateOrMissingSettleFailsNamingTheKey) {
  EXPECT_NONFATAL_FAILURE(ExpectWithinBounds(StopRun("8.5"), "stop"), "speed_steps.1.settle_time_s");
  EXPECT_NONFATAL_FAILURE(ExpectWithinBounds(StopRun("null"), "stop"), "never inside its band");
}

TEST(ScenarioBounds, VelocityRiseMustComeBeforeTheJudgedWindow) {
  const YAML::Node ok = YAML::Load("{fell: false, qp_failures: 0, rise_time_s: 7.7, speed_window_start_s: 20, "
                                   "speed_rms_error_last_10s: 0.015, mean_speed_last_10s: 0.485, "
                                   "lateral_drift_max: 0.104}");
  ExpectWithinBounds(ok, "velocity");
  YAML::Node late = YAML::Clone(ok);
  late["rise_time_s"] = 21.0;
  EXPECT_NONFATAL_FAILURE(ExpectWithinBounds(late, "velocity"), "rise_time_s below speed_window_start_s");
  YAML::Node slow = YAML::Clone(ok);
  slow["mean_speed_last_10s"] = 0.38;  // the lossy board today
  EXPECT_NONFATAL_FAILURE(ExpectWithinBounds(slow, "velocity"), "mean_speed_last_10s");
  YAML::Node fell = YAML::Clone(ok);
  fell["fell"] = true;
  EXPECT_NONFATAL_FAILURE(ExpectWithinBounds(fell, "velocity"), "velocity: fell");
}

}  // namespace
}  // namespace csb
