// How every LCM process of the stack stops (README, "The processes"): SIGINT or SIGTERM ends the tick in progress
// and the process exits 0 (not by the signal, not as an LCM failure when the signal interrupts its wait). Each
// binary is started on its own in a private network namespace, its heartbeat awaited, then signalled.
#include <csignal>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <csb/channels.h>
#include <csb/monotonic_clock.h>
#include <csb/process/child_process.h>
#include <csb/process_status_t.hpp>

#include "temp_path.h"

namespace csb {
namespace {

struct StatusCount {
  int received = 0;
  void On(const lcm::ReceiveBuffer*, const std::string&, const process_status_t*) { ++received; }
};

// Handles messages for `seconds` or until `until` is true.
template <typename Pred>
void HandleFor(lcm::LCM* lcm, double seconds, Pred until) {
  const int64_t end = MonotonicMicros() + static_cast<int64_t>(seconds * 1e6);
  while (MonotonicMicros() < end && !until()) lcm->handleTimeout(10);
}

struct Case {
  const char* name;
  std::vector<std::string> argv;
  int signal;
};

class StopSignals : public ::testing::TestWithParam<Case> {};

TEST_P(StopSignals, TheProcessExitsZero) {
  const Case& c = GetParam();
  csb::Lcm lcm(channel::kDefaultLcmUrl);
  ASSERT_TRUE(lcm.good());
  StatusCount status;
  lcm.subscribe(std::string(channel::kStatusPrefix) + c.name, &StatusCount::On, &status);
  const std::string log = csb::test::TempPath(std::string("stop_") + c.name + "_" + std::to_string(c.signal) + ".log");
  process::ChildProcess child(c.argv, log);
  ASSERT_TRUE(child.started()) << c.argv[0];
  HandleFor(&lcm, 10.0, [&] { return status.received > 0; });
  ASSERT_GT(status.received, 0) << c.name << " published no heartbeat in 10 s:\n" << process::ReadFile(log);
  child.Signal(c.signal);
  EXPECT_EQ(child.Wait(3.0), 0) << c.name << ":\n" << process::ReadFile(log);
}

INSTANTIATE_TEST_SUITE_P(
    Processes, StopSignals,
    ::testing::Values(Case{"controller", {CSB_CONTROLLER_BIN, "--config", CSB_CONTROLLER_CONFIG}, SIGTERM},
                      Case{"controller", {CSB_CONTROLLER_BIN, "--config", CSB_CONTROLLER_CONFIG}, SIGINT},
                      Case{"estimator", {CSB_ESTIMATOR_BIN}, SIGTERM},
                      Case{"sim_bridge", {CSB_SIM_BRIDGE_BIN, "--lockstep", "--duration", "30"}, SIGTERM},
                      Case{"sim_bridge", {CSB_SIM_BRIDGE_BIN, "--realtime", "--duration", "30"}, SIGINT},
                      Case{"operator", {CSB_OPERATOR_BIN}, SIGTERM}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::string(info.param.name) + (info.param.signal == SIGINT ? "_SIGINT" : "_SIGTERM") +
             std::to_string(info.index);
    });

}  // namespace
}  // namespace csb
