// The real hw_bridge binary inside the private network namespace, against RobotPeer on 127.0.0.3 and a stand-in
// controller on LCM: robot packets become robot_output_t, commands become clamped datagrams, silence becomes
// damping, bad datagrams are counted in the status.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include <csb/motor_command_t.hpp>
#include <csb/process_status_t.hpp>
#include <csb/robot_output_t.hpp>

#include "csb/channels.h"
#include "csb/hw_bridge/supervisor_config.h"
#include "robot_peer.h"

namespace csb::hw_bridge {
namespace {

using testing::RobotPeer;

constexpr double kCommandTorque = 450;  // beyond every joint's clamp, below the out-of-range bound
const std::array<double, kNumMotors> kClamped = kMotorTorqueLimit;  // the drives' limits, the shipped clamp

bool IsClampedCommand(const CassieUserIn& in) {
  for (int m = 0; m < kNumMotors; ++m)
    if (std::abs(in.torque[m] - kClamped[m]) > 1e-3) return false;
  return true;
}

bool IsDefaultDamping(const CassieUserIn& in) {
  const auto kd = SupervisorConfig{}.damping.PerMotor();
  for (int m = 0; m < kNumMotors; ++m)
    if (std::abs(in.torque[m] + kd[m] * testing::TypicalVelocity(m)) > 1e-3) return false;
  return true;
}

// The stack's side: reads robot_output_t and status, answers with commands while `commanding`.
struct Controller {
  explicit Controller(lcm::LCM* l) : lcm(l) {}
  lcm::LCM* lcm;
  bool commanding = false;
  int outputs = 0;
  int bad_outputs = 0;
  int seq_gaps = 0;  // samples skipped in seq: a robot datagram the bridge accounted but did not publish
  int64_t last_utime = -1;
  int64_t last_seq = -1;
  std::map<std::string, int64_t> status;
  std::string status_detail;

  void OnOutput(const lcm::ReceiveBuffer*, const std::string&, const csb::robot_output_t* msg) {
    ++outputs;
    if (last_seq >= 0 && msg->seq != last_seq + 1) seq_gaps += static_cast<int>(msg->seq - last_seq - 1);
    bool good = msg->utime > last_utime && msg->seq > last_seq && msg->radio_channel[8] == 1.0 &&
                std::abs(msg->joint_position[kLeftTarsusEncoder] - 1.43) < 1e-6;
    for (int m = 0; m < kNumMotors; ++m)
      good = good && std::abs(msg->motor_velocity[m] - testing::TypicalVelocity(m)) < 1e-6 &&
             std::abs(msg->motor_position[m] + 0.2 * m) < 1e-6;
    if (!good) ++bad_outputs;
    last_utime = msg->utime;
    last_seq = msg->seq;
    if (!commanding) return;
    csb::motor_command_t cmd{};
    cmd.utime = msg->utime;
    cmd.sample_seq = msg->seq;
    cmd.command_seq = outputs;
    cmd.mode = csb::motor_command_t::MODE_TORQUE;
    for (int m = 0; m < kNumMotors; ++m) cmd.torque[m] = kCommandTorque;
    lcm->publish(csb::channel::kMotorCommand, &cmd);
  }
  void OnStatus(const lcm::ReceiveBuffer*, const std::string&, const csb::process_status_t* msg) {
    for (int i = 0; i < msg->num_counters; ++i) status[msg->counter_name[i]] = msg->counter_value[i];
    status_detail = msg->detail;
  }
};

class HwBridgeProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(peer_.ok()) << "cannot bind 127.0.0.3:25000 (run inside CSB_NETNS)";
    ASSERT_TRUE(lcm_.good());
    lcm_.subscribe(csb::channel::kRobotOutput, &Controller::OnOutput, &controller_);
    lcm_.subscribe("STATUS_hw_bridge", &Controller::OnStatus, &controller_);
    pid_ = fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      execl(HW_BRIDGE_BINARY, HW_BRIDGE_BINARY, "--robot-address", "127.0.0.3", "--robot-port", "25000",
            "--local-address", "127.0.0.100", "--local-port", "25001", "--lcm-url", csb::channel::kDefaultLcmUrl,
            "--no-board", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  void TearDown() override {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "hw_bridge did not stop cleanly: " << status;
  }

  // One robot cycle: wait for the bridge's datagram, then, at the robot's next 0.5 ms tick, keep the newest one and
  // answer it, as the robot does, and hand LCM what has arrived. False on silence.
  bool Cycle(CassieUserIn* command) {
    if (!peer_.AwaitDatagram(1000)) return false;
    WaitForNextTick();
    if (!peer_.ReceiveNewestCommand(0, command)) return false;
    peer_.SendState(testing::TypicalState());
    PumpLcm(0);
    return true;
  }
  void WaitForNextTick() {
    timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t now_ns = static_cast<int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
    if (tick_ns_ < 0 || now_ns - tick_ns_ > 10 * kTickNs) tick_ns_ = now_ns;  // first cycle, or after a stall
    tick_ns_ += kTickNs;
    const timespec tick{static_cast<time_t>(tick_ns_ / 1000000000), static_cast<long>(tick_ns_ % 1000000000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &tick, nullptr);
  }
  void PumpLcm(int timeout_ms) {
    while (lcm_.handleTimeout(timeout_ms) > 0) timeout_ms = 0;
  }

  static constexpr int64_t kTickNs = 500000;  // the robot's 2 kHz
  int64_t tick_ns_ = -1;
  RobotPeer peer_;
  csb::Lcm lcm_{csb::channel::kDefaultLcmUrl};
  Controller controller_{&lcm_};
  pid_t pid_ = -1;
};

TEST_F(HwBridgeProcess, PacketsBecomeMessagesCommandsAreClampedAndSilenceDampsWithin15ms) {
  CassieUserIn command;
  ASSERT_TRUE(Cycle(&command)) << "no datagram from hw_bridge within 1 s";
  controller_.commanding = true;
  int clamped = 0;
  for (int i = 0; i < 400 && clamped < 100; ++i) {
    ASSERT_TRUE(Cycle(&command));
    if (IsClampedCommand(command)) ++clamped;
  }
  EXPECT_GE(clamped, 100);
  EXPECT_GE(controller_.outputs, 90);  // one per state sent, less the few still in flight
  EXPECT_EQ(controller_.bad_outputs, 0);
  EXPECT_EQ(controller_.seq_gaps, 0);

  controller_.commanding = false;
  // Datagrams after the last command: held command first, damping by 30 packets (15 ms at 2 kHz).
  int first_damping = -1;
  bool first_was_command = false;
  for (int i = 0; i < 200 && first_damping < 0; ++i) {
    ASSERT_TRUE(Cycle(&command));
    if (i == 0) first_was_command = IsClampedCommand(command);
    if (IsDefaultDamping(command)) first_damping = i;
  }
  EXPECT_TRUE(first_was_command);
  ASSERT_GE(first_damping, 0) << "never switched to damping";
  EXPECT_LE(first_damping, 30);
  std::printf("first damping datagram %d packets after the last command; %d robot outputs checked\n", first_damping,
              controller_.outputs);
  // Round trip measured by the robot's side of the header: each command answers our previous state.
  EXPECT_LE(peer_.header().stats().last_delay, 2);
  // A status after the commands (10 Hz): up to a second of heartbeats until one has timed answers.
  for (int i = 0; i < 20 && controller_.status["answer_latency_count"] <= 0; ++i) PumpLcm(50);
  // The commanded samples' answers are timed (the 10 Hz status may lag the last ones). This stand-in controller
  // answers a sample when the test next pumps LCM, after it has sent the following state: a robot cycle later.
  EXPECT_GE(controller_.status["answer_latency_count"], 50);
  EXPECT_GT(controller_.status["answer_latency_p50_us"], 0);
  EXPECT_LE(controller_.status["answer_latency_p50_us"], controller_.status["answer_latency_p90_us"]);
  EXPECT_LE(controller_.status["answer_latency_p90_us"], controller_.status["answer_latency_p99_us"]);
  EXPECT_LE(controller_.status["answer_latency_p99_us"], controller_.status["answer_latency_max_us"]);
  EXPECT_LT(controller_.status["answer_latency_p50_us"], 2000);
  std::printf("answer latency over %lld samples: p50 %lld, p90 %lld, p99 %lld, max %lld us\n",
              static_cast<long long>(controller_.status["answer_latency_count"]),
              static_cast<long long>(controller_.status["answer_latency_p50_us"]),
              static_cast<long long>(controller_.status["answer_latency_p90_us"]),
              static_cast<long long>(controller_.status["answer_latency_p99_us"]),
              static_cast<long long>(controller_.status["answer_latency_max_us"]));
}

TEST_F(HwBridgeProcess, BadDatagramsAreDroppedAndCountedInTheStatus) {
  CassieUserIn command;
  ASSERT_TRUE(Cycle(&command));
  // The first sample published before the NaN one could supersede it in the bridge's drain.
  for (int i = 0; i < 100 && controller_.outputs < 1; ++i) PumpLcm(10);
  ASSERT_EQ(controller_.outputs, 1);
  const std::vector<uint8_t> short_datagram(100, 0xAB), long_datagram(700, 0xCD);
  peer_.SendRaw(short_datagram.data(), short_datagram.size());
  peer_.SendRaw(long_datagram.data(), long_datagram.size());
  peer_.SendRaw(long_datagram.data(), 60);
  RobotPeer stranger("127.0.0.9", 25000);
  ASSERT_TRUE(stranger.ok());
  stranger.SendState(testing::TypicalState());
  stranger.SendState(testing::TypicalState());
  CassieOut garbage = testing::TypicalState();
  garbage.left_leg.drives[2].velocity = std::nanf("");
  peer_.SendState(garbage);
  // Let the bridge drain the NaN packet on its own (ten of its cycles) before the next good state could supersede
  // it in the same drain. The datagrams it sends meanwhile are folded into one by the next cycle's robot, which
  // keeps the newest, as the robot does.
  usleep(5000);

  const int outputs_before = controller_.outputs;
  for (int i = 0; i < 600; ++i) {  // ~0.3 s of cycles: at least two status messages
    ASSERT_TRUE(Cycle(&command));
  }
  PumpLcm(50);
  EXPECT_GT(controller_.outputs, outputs_before + 100);
  EXPECT_EQ(controller_.bad_outputs, 0);  // the NaN packet never became a message...
  EXPECT_EQ(controller_.seq_gaps, 1);      // ...but it was a sample: its number is missing from seq
  EXPECT_EQ(controller_.status["udp_wrong_size"], 3);
  EXPECT_EQ(controller_.status["udp_foreign_sender"], 2);
  EXPECT_EQ(controller_.status["invalid_robot_packets"], 1);
  // Nothing is lost on loopback: a number skipped in the sequence is a datagram replaced by a newer one in the
  // same drain (when the bridge was descheduled); the NaN packet's own number is accounted, not lost.
  EXPECT_LE(controller_.status["seq_lost"], controller_.status["udp_superseded"]);
  EXPECT_NE(controller_.status_detail.find("no_command"), std::string::npos) << controller_.status_detail;
  std::printf("status counters: udp_wrong_size %lld, udp_foreign_sender %lld, invalid_robot_packets %lld, "
              "udp_superseded %lld, seq_lost %lld\n",
              static_cast<long long>(controller_.status["udp_wrong_size"]),
              static_cast<long long>(controller_.status["udp_foreign_sender"]),
              static_cast<long long>(controller_.status["invalid_robot_packets"]),
              static_cast<long long>(controller_.status["udp_superseded"]),
              static_cast<long long>(controller_.status["seq_lost"]));
}

std::string RunCapturing(const std::string& args, int* exit_code) {
  const std::string cmd = std::string(HW_BRIDGE_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[256];
  while (pipe && fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pipe ? pclose(pipe) : -1;
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

TEST(HwBridgeFlags, BadFlagsAndConfigurationExitWith2) {
  int code = 0;
  std::string out = RunCapturing("--no-board --robot-port notaport", &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("--robot-port"), std::string::npos) << out;
  out = RunCapturing("--no-board --robot-address 10.10.300.3", &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("robot address '10.10.300.3'"), std::string::npos) << out;
  out = RunCapturing("--no-board --config /nonexistent.yaml", &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("/nonexistent.yaml"), std::string::npos) << out;
  out = RunCapturing("--no-board --can-interface can0", &code);
  EXPECT_EQ(code, 2) << "contradictory flags";
}

TEST(HwBridgeFlags, WithoutABoardInterfaceItRefusesToStartUnlessToldNoBoard) {
  int code = 0;
  const std::string out = RunCapturing("--local-address 127.0.0.100", &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("--can-interface"), std::string::npos) << out;
  EXPECT_NE(out.find("--no-board"), std::string::npos) << out;
}

TEST(HwBridgeFlags, ATransportThatCannotBeOpenedExitsWith3) {
  int code = 0;
  std::string out = RunCapturing("--can-interface nosuchcan0 --local-address 127.0.0.100", &code);
  EXPECT_EQ(code, 3);
  EXPECT_NE(out.find("nosuchcan0"), std::string::npos) << out;
  out = RunCapturing("--no-board --local-address 192.0.2.77", &code);  // not an address of this namespace
  EXPECT_EQ(code, 3);
  EXPECT_NE(out.find("cannot bind"), std::string::npos) << out;
}

}  // namespace
}  // namespace csb::hw_bridge
