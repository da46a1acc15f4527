// tools/lcm_relay: every message of the stack's mpudpm network arrives on lcm-spy's udpm network unchanged, and
// URL pairs that would feed the relay its own output are refused. Runs in a private network namespace.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/monotonic_clock.h>

#include "lcm_relay.h"

namespace csb::lcm_relay {
namespace {

struct Heard {
  std::vector<std::pair<std::string, std::string>> messages;  // channel, bytes
  void On(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    messages.emplace_back(channel, std::string(static_cast<const char*>(rbuf->data), rbuf->data_size));
  }
};

TEST(LcmRelay, EveryMessageOfTheStacksNetworkArrivesOnTheSpysUnchanged) {
  csb::Lcm stack(channel::kDefaultLcmUrl), relay_in(channel::kDefaultLcmUrl), spy(channel::kSpyLcmUrl),
      relay_out(channel::kSpyLcmUrl);
  ASSERT_TRUE(stack.good() && relay_in.good() && spy.good() && relay_out.good());
  LcmRelay relay(&relay_in, &relay_out, ".*");
  Heard heard;
  spy.subscribe(".*", &Heard::On, &heard);

  // Channels that mpudpm maps to different ports, a large message that LCM fragments, and an empty one.
  const std::vector<std::string> channels = {channel::kRobotOutput, channel::kMotorCommand, channel::kGroundTruth,
                                             "STATUS_estimator"};
  std::vector<std::pair<std::string, std::string>> sent;
  for (int k = 0; k < 40; ++k) {
    const std::string& ch = channels[k % channels.size()];
    std::string bytes(k == 7 ? 100000 : 16 + k, static_cast<char>('a' + k % 26));
    if (k == 9) bytes.clear();
    sent.emplace_back(ch, bytes);
  }
  // mpudpm learns which ports a regex subscriber must hear from the publishers' channel map: give it a moment.
  for (const std::string& ch : channels) stack.publish(ch, "", 0);
  const int64_t settle = MonotonicMicros() + 500000;
  while (MonotonicMicros() < settle) HandleAvailable(&relay_in, 10), HandleAvailable(&spy, 0);
  heard.messages.clear();
  const int64_t relayed_before = relay.relayed();

  // One message at a time, each given up to 2 s to come through: what is tested is the relay, not whether the
  // kernel's default receive buffers hold a burst of fragmented 100 kB messages on a loaded machine.
  for (const auto& [ch, bytes] : sent) {
    const size_t before = heard.messages.size();
    stack.publish(ch, bytes.data(), bytes.size());
    const int64_t end = MonotonicMicros() + 2000000;
    while (heard.messages.size() == before && MonotonicMicros() < end)
      HandleAvailable(&relay_in, 5), HandleAvailable(&spy, 5);
  }

  EXPECT_EQ(relay.relayed() - relayed_before, static_cast<int64_t>(sent.size()));
  EXPECT_EQ(relay.failed(), 0);
  ASSERT_EQ(heard.messages.size(), sent.size());
  // mpudpm reads its ports in an order of its own: compare per channel, in publishing order.
  for (const std::string& ch : channels) {
    std::vector<std::string> out, in;
    for (const auto& [c, b] : sent) if (c == ch) out.push_back(b);
    for (const auto& [c, b] : heard.messages) if (c == ch) in.push_back(b);
    EXPECT_EQ(in, out) << ch;
  }
}

TEST(LcmRelay, RefusesUrlsThatWouldHearItsOwnOutput) {
  EXPECT_EQ(CheckUrls(channel::kDefaultLcmUrl, channel::kSpyLcmUrl), "");
  EXPECT_NE(CheckUrls("udpm://239.255.76.68:7667?ttl=0", "udpm://239.255.76.68:7667"), "");
  // Another group does not separate two networks on one host: the port does.
  EXPECT_NE(CheckUrls(channel::kDefaultLcmUrl, "udpm://239.255.76.68:7667?ttl=0"), "");
  EXPECT_NE(CheckUrls(channel::kDefaultLcmUrl, "udpm://239.255.76.68:8166?ttl=0"), "");  // mpudpm's last port
  EXPECT_EQ(CheckUrls(channel::kDefaultLcmUrl, "udpm://239.255.76.68:8167?ttl=0"), "");
  EXPECT_NE(CheckUrls("mpudpm://239.255.76.67:9000?nports=16", "udpm://239.255.76.67:9015"), "");
  EXPECT_EQ(CheckUrls("mpudpm://239.255.76.67:9000?nports=16", "udpm://239.255.76.67:9016"), "");
  EXPECT_NE(CheckUrls("udpm://", "udpm://239.255.76.67:7667"), "");  // the provider's default port
  EXPECT_NE(CheckUrls("", channel::kSpyLcmUrl), "");
}

}  // namespace
}  // namespace csb::lcm_relay
