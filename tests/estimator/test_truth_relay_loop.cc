// estimator --from-truth over LCM (in a private network namespace): ground truth with impossible array counts is
// counted and dropped; the relay keeps running and relays the next good message.
#include "csb/estimator/truth_relay_loop.h"

#include <csignal>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>

namespace csb::estimator {
namespace {

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

ground_truth_t Truth(int64_t utime) {
  ground_truth_t t{};
  t.utime = utime;
  t.pelvis_orientation[0] = 1.0;
  return t;
}

// Finding 3 of docs/reliability.md: nq near 2^31 made decode() allocate gigabytes and end the process.
TEST(TruthRelayLoop, TruthWithImpossibleCountsIsCountedAndTheNextOneRelayed) {
  csb::Lcm relay_lcm(channel::kDefaultLcmUrl), probe(channel::kDefaultLcmUrl);
  ASSERT_TRUE(relay_lcm.good() && probe.good());
  process_status_t status{};
  int robot_states = 0;
  CheckedSubscription<process_status_t> status_sub(&probe, std::string(channel::kStatusPrefix) + "estimator",
                                                   [&](const process_status_t& s) { status = s; });
  CheckedSubscription<robot_state_t> state_sub(&probe, channel::kRobotState, [&](const robot_state_t&) { ++robot_states; });

  TruthRelayLoop relay(&relay_lcm);
  volatile std::sig_atomic_t stop = 0;
  int rc = -1;
  std::thread loop([&] { rc = relay.Run(&stop, 5.0); });

  const std::vector<uint8_t> huge = ReadBytes(CSB_FUZZ_CORPUS "/lcm_ground_truth_t/regression-huge-nq");
  ASSERT_FALSE(huge.empty());
  probe.publish(channel::kGroundTruth, huge.data(), static_cast<unsigned>(huge.size()));
  const ground_truth_t good = Truth(1000);
  probe.publish(channel::kGroundTruth, &good);
  for (int i = 0; i < 40; ++i) HandleAvailable(&probe, 10);  // > 2 status periods
  stop = 1;
  loop.join();
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(robot_states, 1);
  int64_t undecodable = -1, relayed = -1;
  for (int i = 0; i < status.num_counters; ++i) {
    if (status.counter_name[i] == "undecodable_truth") undecodable = status.counter_value[i];
    if (status.counter_name[i] == "truth_relayed") relayed = status.counter_value[i];
  }
  EXPECT_EQ(undecodable, 1);
  EXPECT_EQ(relayed, 1);
}

}  // namespace
}  // namespace csb::estimator
