// The bridge's heartbeat on STATUS_hw_bridge through the shared StatusPublisher: health state, every drop, loss and
// transition counter, and the answer latency's percentiles. Counters are registered once at construction.
#pragma once

#include <array>
#include <cstdint>

#include <lcm/lcm-cpp.hpp>

#include "csb/hw_bridge/answer_latency.h"
#include "csb/hw_bridge/board_can_protocol.h"
#include "csb/hw_bridge/can_transport.h"
#include "csb/hw_bridge/safety_supervisor.h"
#include "csb/hw_bridge/sequence_header.h"
#include "csb/hw_bridge/udp_transport.h"
#include "csb/lcm_util/status_publisher.h"

namespace csb::hw_bridge {

struct HwBridgeCounters;

struct StatusInputs {
  const HwBridgeCounters& bridge;
  const UdpCounters& udp;
  const SequenceStats& sequence;
  const SupervisorCounters& supervisor;
  SupervisorMode mode;
  const BoardCanCounters& board;
  CanTransportCounters can;
  LatencySummary answer_latency;
  bool board_attached = false;
  bool robot_live = false;  // a robot packet came recently
  int64_t transport_delay_us = -1;  // the measure carried to the controller on each robot output; -1: none
};

// The status state for the supervisor's mode and the robot link.
int8_t BridgeStatusState(SupervisorMode mode, bool robot_live);

class BridgeStatus {
 public:
  explicit BridgeStatus(lcm::LCM* lcm);

  // Copies the inputs into the counters and publishes at now_us (monotonic).
  void Publish(const StatusInputs& in, int64_t now_us);

 private:
  StatusPublisher publisher_;
  std::array<int, 64> index_{};
  int registered_ = 0;
  int Register(const char* name);
};

}  // namespace csb::hw_bridge
