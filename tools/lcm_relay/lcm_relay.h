// Republishes every message of one LCM network on another, unchanged (channel, bytes). The stack's default
// transport is mpudpm, which only LCM's C library speaks; Java's lcm-spy listens on udpm, so tools/lcm-spy puts
// this relay between the two. One way only, so a relay cannot feed its own input.
#pragma once

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

namespace csb::lcm_relay {

// Checks that the two URLs can be relayed between: both given, on UDP ports that do not overlap (whatever their
// multicast groups: see lcm_relay.cc), so that the relay never hears what it publishes. Returns "" or the reason.
std::string CheckUrls(const std::string& from_url, const std::string& to_url);

class LcmRelay {
 public:
  // `from` and `to` must outlive the relay; `channels` is an LCM channel regex (".*": every channel).
  LcmRelay(lcm::LCM* from, lcm::LCM* to, const std::string& channels);

  int64_t relayed() const { return relayed_; }
  int64_t failed() const { return failed_; }  // messages the output network refused (counted, not retried)

 private:
  void Forward(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM* to_;
  int64_t relayed_ = 0, failed_ = 0;
};

}  // namespace csb::lcm_relay
