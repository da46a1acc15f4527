// hw_bridge's per-cycle path does not touch the heap in steady state: counts every heap request during thousands of
// 2 kHz cycles of BridgeCycle, the work HwBridge does between its sockets (robot datagram in and its robot_output_t
// encoded; the controller's command decoded and supervised; the command datagram out; the board's CAN frames of a
// 1 kHz sample and their board_sensors_t encoded). malloc and its relatives are counted as well as operator new.
#include <array>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "heap_request_counter.h"

#include "csb/hw_bridge/answer_latency.h"
#include "csb/hw_bridge/board_can_protocol.h"
#include "csb/hw_bridge/bridge_cycle.h"
#include "csb/hw_bridge/cassie_out.h"
#include "csb/hw_bridge/sequence_header.h"
#include "csb/hw_bridge/supervisor_config.h"
#include "robot_peer.h"

namespace csb::hw_bridge {
namespace {

constexpr int64_t kCycleUs = 500;     // 2 kHz
constexpr int kBoardEveryCycles = 2;  // the board node samples at 1 kHz
constexpr int kWarmUpCycles = 100;
constexpr int kMeasuredCycles = 10000;  // 5 s

// The robot's side of the link: its state moving a little every cycle, its header accounting the bridge's
// datagrams as the robot does.
class RobotSide {
 public:
  RobotSide() : state_(testing::TypicalState()) {}

  void WriteDatagram(int64_t cycle, uint8_t* datagram) {
    CassieOut s = state_;
    for (CassieLeg* leg : {&s.left_leg, &s.right_leg}) {
      for (CassieDrive& d : leg->drives) d.position += 1e-4f * static_cast<float>(cycle % 100);
    }
    s.vector_nav.angular_velocity[2] = 1e-3f * static_cast<float>(cycle % 10);
    header_.Write(datagram);
    PackCassieOut(s, datagram + kHeaderSize);
  }
  void OnCommandDatagram(const uint8_t* datagram) { header_.OnReceive(datagram); }

 private:
  CassieOut state_;
  SequenceHeader header_;
};

// The board node: one sample, four frames, every kBoardEveryCycles cycles.
void BoardFrames(int64_t sample, std::array<can_frame, kBoardFramesPerSample>* frames) {
  BoardSample s;
  s.counter = static_cast<uint8_t>(sample);
  s.pad_angle_back = 0.01 * static_cast<double>(sample % 20);
  s.pad_angle_front = -s.pad_angle_back;
  s.wheel_speed = {14.0, 14.2, 14.1, 13.9};
  s.gyro = {0.0, 0.0, 0.05};
  s.accel = {0.0, 0.0, 9.81};
  EncodeBoardSample(s, frames);
}

// What the controller sends for each robot sample, as the wire bytes LCM hands the bridge's subscription.
void WriteCommand(int64_t cycle, std::vector<uint8_t>* bytes) {
  motor_command_t c{};
  c.utime = cycle * kCycleUs;
  c.sample_seq = cycle;
  c.command_seq = cycle;
  c.mode = motor_command_t::MODE_TORQUE;
  for (int m = 0; m < kNumMotors; ++m) c.torque[m] = 10.0 + 0.01 * static_cast<double>(m + cycle % 50);
  c.encode(bytes->data(), 0, c.getEncodedSize());
}

// The bridge's own cycle, fed as HwBridge feeds it, plus what the test checks the cycle did.
struct Bridge {
  explicit Bridge(const SupervisorConfig& config) : cycle(config) {
    command_bytes.resize(static_cast<size_t>(motor_command_t{}.getEncodedSize()));
  }
  BridgeCycle cycle;
  AnswerLatency latency;  // recorded per sample, as HwBridge does
  motor_command_t command{};
  std::vector<uint8_t> command_bytes;  // the wire bytes LCM hands the bridge's subscription
  int64_t invalid_robot_packets = 0, commands_sent_at_once = 0, board_samples = 0, encode_errors = 0;
};

void RunCycle(int64_t k, RobotSide* robot, Bridge* bridge) {
  std::array<uint8_t, kRobotDatagramSize> robot_datagram{};
  std::array<uint8_t, kCommandDatagramSize> command_datagram{};
  std::array<can_frame, kBoardFramesPerSample> frames{};
  const int64_t now = k * kCycleUs;
  robot->WriteDatagram(k, robot_datagram.data());
  if (bridge->cycle.OnRobotDatagram(robot_datagram.data(), now)) {
    if (bridge->cycle.EncodeRobotOutput().size < 0) ++bridge->encode_errors;
  } else {
    ++bridge->invalid_robot_packets;
  }
  WriteCommand(k, &bridge->command_bytes);
  const int decoded =
      bridge->command.decode(bridge->command_bytes.data(), 0, static_cast<int>(bridge->command_bytes.size()));
  if (decoded > 0) bridge->latency.Record(now, now + 100 + k % 37);
  if (decoded > 0 && bridge->cycle.OnCommand(bridge->command, now + 100)) ++bridge->commands_sent_at_once;
  bridge->cycle.WriteCommandDatagram(now + 100, command_datagram.data());
  robot->OnCommandDatagram(command_datagram.data());
  if (k % kBoardEveryCycles == 0) {
    BoardFrames(k / kBoardEveryCycles, &frames);
    for (const can_frame& f : frames) {
      if (!bridge->cycle.OnBoardFrame(f, now)) continue;
      ++bridge->board_samples;
      if (bridge->cycle.EncodeBoardSensors().size < 0) ++bridge->encode_errors;
    }
  }
}

TEST(HwBridgeRealTime, CyclesDoNotAllocate) {
  std::string error;
  const auto config = LoadSupervisorConfig(CSB_HW_BRIDGE_CONFIG_FILE, &error);
  ASSERT_TRUE(config) << error;
  RobotSide robot;
  Bridge bridge(*config);
  for (int64_t k = 0; k < kWarmUpCycles; ++k) RunCycle(k, &robot, &bridge);

  const long before = csb::testing::HeapRequests();
  for (int64_t k = kWarmUpCycles; k < kWarmUpCycles + kMeasuredCycles; ++k) RunCycle(k, &robot, &bridge);
  const long measured = csb::testing::HeapRequests() - before;
  EXPECT_EQ(measured, 0);

  EXPECT_TRUE(csb::testing::CounterSeesNewAndMalloc()) << "the counter is blind: this check could not fail";

  // The measured cycles ran the full path: every datagram valid and accounted without loss, the controller's
  // command passed through (not damping), every board sample assembled from well-formed frames.
  const int64_t cycles = kWarmUpCycles + kMeasuredCycles;
  const BridgeCycle& cycle = bridge.cycle;
  EXPECT_EQ(bridge.invalid_robot_packets, 0);
  EXPECT_EQ(bridge.encode_errors, 0);
  EXPECT_EQ(bridge.commands_sent_at_once, cycles);  // each command answered the newest sample
  EXPECT_EQ(cycle.header().stats().lost, 0u);
  EXPECT_EQ(cycle.header().stats().repeated_or_reordered, 0u);
  EXPECT_EQ(cycle.supervisor_mode(), SupervisorMode::kCommand);
  EXPECT_EQ(cycle.supervisor().counters().commands, static_cast<uint64_t>(cycles));
  EXPECT_EQ(cycle.supervisor().counters().invalid_commands, 0u);
  EXPECT_EQ(bridge.board_samples, cycles / kBoardEveryCycles);
  const BoardCanCounters& can = cycle.board_decoder().counters();
  EXPECT_EQ(can.frames, static_cast<uint64_t>(kBoardFramesPerSample * cycles / kBoardEveryCycles));
  EXPECT_EQ(can.bad_checksum + can.wrong_length + can.unknown_id + can.incomplete_sets, 0u);
  EXPECT_NEAR(cycle.board_sensors().wheel_speed[0], 14.0, 0.01);
  const LatencySummary latency = bridge.latency.Summary();
  EXPECT_EQ(latency.count, static_cast<uint64_t>(cycles));
  EXPECT_EQ(latency.max_us, 136);
}

}  // namespace
}  // namespace csb::hw_bridge
