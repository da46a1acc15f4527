// The bridge between the robot (UDP), the board's sensor node (CAN) and the stack (LCM). One thread, one poll:
// a robot datagram is published as robot_output_t the moment it arrives; a command answering the newest sample
// is checked by the supervisor and sent at once. When that command has not come by the answer deadline after the
// sample, the supervisor's output (the held command, damping or zero) is sent instead. Exactly one datagram goes
// out per robot sample: the robot keeps only the newest datagram of its cycle, so a second one would only show up
// as a header skip and a superseded command. A command that comes after its sample's datagram left is held for the
// next sample. With no robot sample at all (the robot not yet streaming, or gone), the supervisor's output goes
// out once a period.
#pragma once

#include <array>
#include <csignal>
#include <cstdint>
#include <optional>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <csb/motor_command_t.hpp>
#include <csb/transport_delay_window.h>

#include "csb/hw_bridge/answer_latency.h"
#include "csb/hw_bridge/bridge_cycle.h"
#include "csb/hw_bridge/can_transport.h"
#include "csb/hw_bridge/status_report.h"
#include "csb/hw_bridge/udp_transport.h"

namespace csb::hw_bridge {

struct HwBridgeTiming {
  int64_t period_us = 500;             // the robot's cycle (2 kHz)
  int64_t answer_deadline_us = 300;    // after a robot sample: send the held output if no command answered it
  int64_t late_answer_us = 400;        // a sample's datagram sent later than this is likely to miss the robot's tick
  int64_t status_period_us = 100000;   // process_status_t at 10 Hz
  int64_t robot_silence_us = 100000;   // no robot packet for this long: status says stale input
};

struct HwBridgeCounters {
  uint64_t robot_outputs = 0;          // robot_output_t published
  uint64_t invalid_robot_packets = 0;  // right size, from the robot, but non-finite readings: dropped
  uint64_t command_sends = 0;          // datagrams sent as soon as the command for the newest sample came
  uint64_t period_sends = 0;           // datagrams sent because the answer deadline or the period ran out
  uint64_t late_periods = 0;           // period sends (no robot stream) more than one period behind schedule
  uint64_t late_answers = 0;           // a sample's datagram sent more than late_answer_us after the sample
  uint64_t late_commands = 0;          // commands for the newest sample that came after its datagram left
  uint64_t board_samples = 0;          // board_sensors_t published
  uint64_t lcm_errors = 0;
};

class HwBridge {
 public:
  // lcm must outlive the bridge; can is absent when no board is attached.
  HwBridge(lcm::LCM* lcm, UdpTransport udp, std::optional<CanTransport> can, const SupervisorConfig& supervisor,
           const HwBridgeTiming& timing);
  HwBridge(const HwBridge&) = delete;
  HwBridge& operator=(const HwBridge&) = delete;

  // Waits until input is ready or the next send is due (at most one period) and handles what is there.
  void PollOnce();

  // PollOnce until *stop becomes non-zero, then a last status. Returns 0.
  int Run(const volatile std::sig_atomic_t* stop);

  // Sample-to-command latency of the run so far (publish of robot_output_t to its motor command's arrival).
  LatencySummary answer_latency() const { return latency_.Summary(); }

  const HwBridgeCounters& counters() const { return counters_; }
  const UdpCounters& udp_counters() const { return udp_.counters(); }
  const SequenceStats& sequence_stats() const { return cycle_.header().stats(); }
  const SupervisorCounters& supervisor_counters() const { return cycle_.supervisor().counters(); }
  const BoardCanCounters& board_counters() const { return cycle_.board_decoder().counters(); }

 private:
  void HandleRobotDatagram(int64_t now);
  void HandleBoardFrames(int64_t now);
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string& channel, const csb::motor_command_t* command);
  void SendCommand(int64_t now);
  void SendDue(int64_t now);
  bool RobotStreaming(int64_t now) const;
  void PublishStatus(int64_t now);

  lcm::LCM* lcm_;
  UdpTransport udp_;
  std::optional<CanTransport> can_;
  BridgeCycle cycle_;
  HwBridgeTiming timing_;
  HwBridgeCounters counters_;
  AnswerLatency latency_;
  // The controller's transport delay: the wall-clock latency of the answered samples, averaged over the last 0.5 s,
  // carried on every robot output (the controller falls back to its configured delay when none is measured).
  TransportDelayWindow transport_delay_;
  BridgeStatus status_;

  int64_t now_ = 0;  // monotonic time of the current poll pass, us: the message time of everything it produces
  int64_t next_send_ = 0;
  int64_t next_status_ = 0;
  int64_t last_robot_packet_ = -1;
  // When each of the newest samples was published, for the answer latency of late answers too.
  struct Published {
    int64_t seq = -1;
    int64_t at_us = 0;
    bool answered = false;
  };
  static constexpr size_t kTimedSamples = 64;  // 32 ms of samples: an older answer is not timed
  std::array<Published, kTimedSamples> published_{};

  // Preallocated so that a cycle does not touch the heap.
  std::array<uint8_t, kRobotDatagramSize> robot_datagram_{};
  std::array<uint8_t, kCommandDatagramSize> command_datagram_{};
};

}  // namespace csb::hw_bridge
