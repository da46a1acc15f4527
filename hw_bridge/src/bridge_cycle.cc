#include "csb/hw_bridge/bridge_cycle.h"

#include <algorithm>

#include "csb/hw_bridge/robot_output_conversion.h"

namespace csb::hw_bridge {

BridgeCycle::BridgeCycle(const SupervisorConfig& supervisor) : supervisor_(supervisor) {
  encode_buffer_.resize(
      static_cast<size_t>(std::max(robot_output_.getEncodedSize(), board_sensors_.getEncodedSize())));
}

bool BridgeCycle::OnRobotDatagram(const uint8_t* datagram, int64_t now) {
  UnpackCassieOut(datagram + kHeaderSize, &robot_packet_);
  // The robot sent it in its cycle whatever its readings: its header counts, or every bad reading would show up as
  // a lost packet and shift the round-trip figure.
  header_.OnReceive(datagram);
  ++latest_sample_seq_;
  ToRobotOutput(robot_packet_, now, latest_sample_seq_, &robot_output_);
  supervisor_.OnRobotOutput(robot_output_);
  return HasFiniteReadings(robot_packet_);
}

bool BridgeCycle::OnCommand(const csb::motor_command_t& command, int64_t now) {
  supervisor_.OnCommand(command, now);
  if (command.sample_seq != latest_sample_seq_ || sample_answered()) return false;
  MarkSampleAnswered();
  return true;
}

void BridgeCycle::WriteCommandDatagram(int64_t now, uint8_t* datagram) {
  supervisor_.Step(now, &torque_);
  ToCassieUserIn(torque_, &command_packet_);
  header_.Write(datagram);
  PackCassieUserIn(command_packet_, datagram + kHeaderSize);
}

bool BridgeCycle::OnBoardFrame(const can_frame& frame, int64_t now) {
  return board_decoder_.OnFrame(frame, now, &board_sensors_);
}

}  // namespace csb::hw_bridge
