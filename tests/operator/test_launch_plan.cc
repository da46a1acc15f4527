// The launcher's plan (what starts, in which order, with which files) and its heartbeat watch, on their own.
#include "heartbeat_watch.h"
#include "launch_plan.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace csb::launch {
namespace {

Layout FakeLayout() {
  Layout l;
  l.sim_bridge = "/b/sim_bridge";
  l.hw_bridge = "/b/hw_bridge";
  l.estimator = "/b/estimator";
  l.controller = "/b/controller";
  l.operator_radio = "/b/operator";
  l.lcm_logger = "/usr/bin/lcm-logger";
  l.model_dir = "/m";
  l.urdf = "/m/cassie_reduced.urdf";
  l.sim_config = "/c/sim_bridge.yaml";
  l.hw_bridge_config = "/c/hw_bridge.yaml";
  l.estimator_config = "/c/estimator.yaml";
  l.controller_config = "/c/controller.yaml";
  l.operator_config = "/c/operator.yaml";
  return l;
}

std::vector<std::string> Names(const std::vector<ProcessSpec>& plan) {
  std::vector<std::string> names;
  for (const ProcessSpec& p : plan) names.push_back(p.name);
  return names;
}

bool Has(const ProcessSpec& p, const std::vector<std::string>& args) {
  return std::search(p.argv.begin(), p.argv.end(), args.begin(), args.end()) != p.argv.end();
}

TEST(LaunchPlan, TheRobotSetupStartsFromTheBridgeToTheOperatorWithItsConfigs) {
  LaunchOptions o;
  o.setup = "robot";
  o.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  o.run_dir = "/r";
  std::string error;
  const auto plan = MakePlan(o, FakeLayout(), &error);
  ASSERT_TRUE(plan) << error;
  EXPECT_EQ(Names(*plan), (std::vector<std::string>{"lcm_logger", "hw_bridge", "estimator", "controller", "operator"}));
  EXPECT_FALSE((*plan)[0].heartbeat);
  // Debian's lcm-logger refuses its short -l; the URL goes in the long form.
  EXPECT_TRUE(Has((*plan)[0], {"--lcm-url=udpm://239.255.76.67:7667?ttl=0", "/r/run.lcmlog"}));
  EXPECT_TRUE(Has((*plan)[1], {"--can-interface", "can0"}));
  EXPECT_TRUE(Has((*plan)[1], {"--config", "/c/hw_bridge.yaml"}));
  EXPECT_TRUE(Has((*plan)[3], {"--mode", "damping"})) << "on the robot the controller waits for the switch";
  EXPECT_TRUE(Has((*plan)[4], {"--config", "/c/operator.yaml"}));
  o.no_board = true;
  EXPECT_TRUE(Has((*MakePlan(o, FakeLayout(), &error))[1], {"--no-board"}));
}

TEST(LaunchPlan, TheSimSetupRunsInRealTimeAndStands) {
  LaunchOptions o;
  o.setup = "sim";
  o.lcm_url = "udpm://x";
  std::string error;
  const auto plan = MakePlan(o, FakeLayout(), &error);
  ASSERT_TRUE(plan) << error;
  // The simulated robot falls from its first step on: whatever answers it is up before it.
  EXPECT_EQ(Names(*plan), (std::vector<std::string>{"lcm_logger", "estimator", "controller", "sim_bridge"}));
  EXPECT_TRUE(Has((*plan)[3], {"--realtime", "--scene", "/m/scene_flat.xml"}));
  EXPECT_FALSE(Has((*plan)[3], {"--viewer"}));
  EXPECT_TRUE(Has((*plan)[2], {"--mode", "stand"}));
  o.viewer = true;
  o.lockstep = true;
  const auto lockstep = MakePlan(o, FakeLayout(), &error);
  EXPECT_TRUE(Has((*lockstep)[3], {"--viewer"}));
  EXPECT_TRUE(Has((*lockstep)[3], {"--lockstep"}));
  EXPECT_FALSE(Has((*lockstep)[3], {"--realtime"}));
  o.setup = "moon";
  EXPECT_FALSE(MakePlan(o, FakeLayout(), &error));
  EXPECT_NE(error.find("unknown setup 'moon'"), std::string::npos);
}

TEST(LaunchPlan, MissingBinariesAndConfigsAreListed) {
  LaunchOptions o;
  o.setup = "sim";
  std::string error;
  const std::string missing = MissingFiles(*MakePlan(o, FakeLayout(), &error), FakeLayout());
  EXPECT_NE(missing.find("binary /b/sim_bridge (sim_bridge)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("config /c/controller.yaml (controller)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("urdf /m/cassie_reduced.urdf (estimator)"), std::string::npos) << missing;
}

process_status_t Status(const std::string& process, int8_t state, const std::string& detail) {
  process_status_t s{};
  s.process = process;
  s.state = state;
  s.detail = detail;
  return s;
}

TEST(HeartbeatWatch, ReportsFirstBeatsChangesAndSilence) {
  HeartbeatWatch watch(/*grace_us=*/5000000, /*silence_us=*/1000000);
  watch.Expect("controller", 0);
  watch.Expect("estimator", 0);
  watch.OnStatus(Status("controller", process_status_t::STATE_OK, "stand"), 100000);
  watch.OnStatus(Status("teleop_or_other", process_status_t::STATE_FAULT, "x"), 100000);  // not ours: ignored
  auto events = watch.Poll(200000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text, "controller: ok (stand)");
  watch.OnStatus(Status("controller", process_status_t::STATE_OK, "stand"), 300000);
  EXPECT_TRUE(watch.Poll(400000).empty()) << "nothing changed";
  watch.OnStatus(Status("controller", process_status_t::STATE_FAULT, "tilt"), 500000);
  events = watch.Poll(600000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text, "controller: FAULT (tilt)");
  EXPECT_FALSE(watch.AnySilent());
  events = watch.Poll(5100000);  // the estimator never beat; the controller stopped 4.6 s ago
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events[0].silent && events[1].silent);
  EXPECT_EQ(events[0].text, "controller: silent for 4.6 s");
  EXPECT_EQ(events[1].text, "estimator: no heartbeat 5.1 s after its start");
  EXPECT_TRUE(watch.AnySilent());
  EXPECT_TRUE(watch.Poll(5200000).empty()) << "silence is reported once";
  watch.OnStatus(Status("controller", process_status_t::STATE_FAULT, "tilt"), 5300000);
  EXPECT_EQ(watch.Poll(5400000).size(), 1u) << "back: reported again";
}

}  // namespace
}  // namespace csb::launch
