// Heartbeat of a process: its health state and named counters, published as process_status_t on
// "STATUS_<process>". Counters are registered once at start-up; incrementing one per tick does not allocate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <csb/process_status_t.hpp>

#include "csb/monotonic_clock.h"  // the clock of the heartbeats

namespace csb {

class StatusPublisher {
 public:
  StatusPublisher(lcm::LCM* lcm, std::string process);

  // Registers a counter and returns its index; call before the loop starts.
  int AddCounter(const std::string& name);
  void Increment(int counter, int64_t by = 1) { status_.counter_value[counter] += by; }
  void Set(int counter, int64_t value) { status_.counter_value[counter] = value; }
  int64_t Value(int counter) const { return status_.counter_value[counter]; }

  // The detail string is only copied when it or the state changes, so the steady state does not allocate.
  void SetState(int8_t state, const char* detail);
  int8_t state() const { return status_.state; }

  // Publishes when at least `period_us` of wall time has passed since the last publish (or always if forced).
  void MaybePublish(int64_t now_us, int64_t period_us = 100000, bool force = false);

  const std::string& channel() const { return channel_; }

 private:
  lcm::LCM* lcm_;
  std::string channel_;
  process_status_t status_;
  int64_t last_publish_us_ = -1;
};

}  // namespace csb
