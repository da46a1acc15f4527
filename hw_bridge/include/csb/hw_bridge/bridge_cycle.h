// What hw_bridge computes between its sockets, one piece with no I/O so that tests run exactly the bridge's path:
// a robot datagram becomes robot_output_t (checked, its header accounted, seen by the supervisor) encoded for LCM;
// the controller's command goes to the supervisor; the supervisor's output becomes the command datagram; board CAN
// frames become board_sensors_t. Everything is preallocated at construction: no call touches the heap.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <csb/board_sensors_t.hpp>
#include <csb/motor_command_t.hpp>
#include <csb/robot_output_t.hpp>

#include "csb/hw_bridge/board_can_protocol.h"
#include "csb/hw_bridge/cassie_out.h"
#include "csb/hw_bridge/cassie_user_in.h"
#include "csb/hw_bridge/safety_supervisor.h"
#include "csb/hw_bridge/sequence_header.h"

namespace csb::hw_bridge {

inline constexpr size_t kRobotDatagramSize = kHeaderSize + kCassieOutSize;       // 699
inline constexpr size_t kCommandDatagramSize = kHeaderSize + kCassieUserInSize;  // 60

// A message encoded in the cycle's buffer, valid until the next encode; size < 0 when it could not be encoded.
struct EncodedMessage {
  const uint8_t* data = nullptr;
  int size = -1;
};

class BridgeCycle {
 public:
  explicit BridgeCycle(const SupervisorConfig& supervisor);

  // A robot datagram of kRobotDatagramSize bytes, read at monotonic time now (us). It is always a sample: its
  // header is accounted, it takes the next sample number and the supervisor sees it (its stop switch, and a
  // non-finite speed counts towards the velocity trip). False when a motor or joint reading is not finite: then it
  // is not to be published (the estimator sees a gap of one in seq). True: robot_output() is the newest sample.
  bool OnRobotDatagram(const uint8_t* datagram, int64_t now);

  // The controller's command at now. True when it answers the newest sample and that sample has had no datagram
  // yet: the caller sends it at once. Otherwise (an older sample, or the deadline's datagram already went) it only
  // updates what the supervisor holds, which the next sample's datagram carries: one datagram per robot sample.
  bool OnCommand(const csb::motor_command_t& command, int64_t now);

  // The newest sample has had its datagram (the controller's command, or the held output at the deadline).
  void MarkSampleAnswered() { answered_seq_ = latest_sample_seq_; }
  bool sample_answered() const { return answered_seq_ == latest_sample_seq_; }

  // The supervisor's output at now as the kCommandDatagramSize-byte command datagram.
  void WriteCommandDatagram(int64_t now, uint8_t* datagram);

  // One board CAN frame at now: true when it completed a sample, then in board_sensors().
  bool OnBoardFrame(const can_frame& frame, int64_t now);

  // The bridge's transport delay measure, carried on the newest sample's robot output for the controller.
  void SetTransportDelay(bool measured, int32_t delay_us) {
    robot_output_.transport_delay_measured = measured;
    robot_output_.transport_delay_us = measured ? delay_us : 0;
  }

  EncodedMessage EncodeRobotOutput() { return Encode(robot_output_); }
  EncodedMessage EncodeBoardSensors() { return Encode(board_sensors_); }

  const csb::robot_output_t& robot_output() const { return robot_output_; }
  const csb::board_sensors_t& board_sensors() const { return board_sensors_; }
  csb::board_sensors_t* mutable_board_sensors() { return &board_sensors_; }  // filled by CanTransport::Drain
  BoardCanDecoder* mutable_board_decoder() { return &board_decoder_; }  // fed by CanTransport::Drain
  const BoardCanDecoder& board_decoder() const { return board_decoder_; }
  const SafetySupervisor& supervisor() const { return supervisor_; }
  SupervisorMode supervisor_mode() const { return supervisor_.mode(); }
  const SequenceHeader& header() const { return header_; }
  int64_t latest_sample_seq() const { return latest_sample_seq_; }

 private:
  template <class Message>
  EncodedMessage Encode(const Message& msg) {
    const int size = msg.getEncodedSize();
    if (size > static_cast<int>(encode_buffer_.size()) || msg.encode(encode_buffer_.data(), 0, size) != size) {
      return {};
    }
    return {encode_buffer_.data(), size};
  }

  SafetySupervisor supervisor_;
  SequenceHeader header_;
  BoardCanDecoder board_decoder_;
  CassieOut robot_packet_;
  CassieUserIn command_packet_;
  csb::robot_output_t robot_output_{};
  csb::board_sensors_t board_sensors_{};
  std::array<double, kNumMotors> torque_{};
  std::vector<uint8_t> encode_buffer_;  // sized at construction for every message encoded per cycle
  int64_t latest_sample_seq_ = -1;
  int64_t answered_seq_ = -1;  // newest sample a datagram was sent for
};

}  // namespace csb::hw_bridge
