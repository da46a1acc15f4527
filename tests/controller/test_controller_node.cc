// The controller process's loop over LCM (in a private network namespace): what it does with operator commands
// that are undecodable, malformed, stale or reordered. Each is refused and counted in its status; none stops the
// process.
#include "csb/controller/controller_node.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>

namespace csb::controller {
namespace {

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

template <typename Message>
std::vector<uint8_t> Encode(const Message& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

operator_command_t Stand(int64_t utime) {
  operator_command_t c{};
  c.utime = utime;
  c.mode = operator_command_t::MODE_STAND;
  return c;
}

class ControllerNodeTest : public ::testing::Test {
 protected:
  ControllerNodeTest()
      : lcm_(channel::kDefaultLcmUrl),
        probe_(channel::kDefaultLcmUrl),
        status_sub_(&probe_, std::string(channel::kStatusPrefix) + "controller",
                    [this](const process_status_t& s) { status_ = s; }) {}

  // Runs the node over what was published, then reads its last status.
  void RunNode(ControllerNode* node) {
    ASSERT_EQ(node->Run(0.4), 0);
    for (int i = 0; i < 20; ++i) HandleAvailable(&probe_, 10);
    ASSERT_FALSE(status_.counter_name.empty()) << "no status from the controller";
  }
  int64_t Counter(const std::string& name) const {
    for (int i = 0; i < status_.num_counters; ++i)
      if (status_.counter_name[i] == name) return status_.counter_value[i];
    ADD_FAILURE() << "no counter " << name;
    return -1;
  }
  void PublishRaw(const std::string& channel, const std::vector<uint8_t>& bytes) {
    ASSERT_EQ(probe_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size())), 0);
  }

  csb::Lcm lcm_, probe_;
  CheckedSubscription<process_status_t> status_sub_;
  process_status_t status_{};
  const ControllerConfig config_ = LoadControllerConfig(CSB_CONTROLLER_CONFIG);
};

// A standing Cassie's state for sample `seq` (the joints of the nominal stance, roughly) and its board state,
// whose heading changes with every sample so that a tick shows which board state it used.
robot_state_t StandingState(int64_t seq) {
  robot_state_t s{};
  s.utime = 1'000'000 + 500 * seq;
  s.sample_seq = seq;
  s.pelvis_position[2] = 1.0;
  s.pelvis_orientation[0] = 1.0;
  const double stance[7] = {0.0, 0.0, 0.5, -1.2, 0.0, 1.4, -1.6};  // per leg: roll, yaw, pitch, knee, shin, tarsus, toe
  for (int leg = 0; leg < 2; ++leg)
    for (int j = 0; j < 7; ++j) s.joint_position[7 * leg + j] = stance[j];
  return s;
}

board_state_t BoardStateOf(int64_t seq) {
  board_state_t b{};
  b.utime = 1'000'000 + 500 * seq;
  b.sample_seq = seq;
  b.theta = M_PI / 2 + 0.02 * static_cast<double>(seq);
  b.thetad = 0.1;
  return b;
}

// Finding 3 of docs/reliability.md: a 100-byte message claiming 2^31 path points made decode() allocate 16 GB,
// and a negative count threw out of the LCM handler; both ended the process.
TEST_F(ControllerNodeTest, OperatorCommandsWithImpossibleCountsAreCountedNotDecoded) {
  ASSERT_TRUE(lcm_.good() && probe_.good());
  ControllerNode node(&lcm_, config_, operator_command_t::MODE_DAMPING);
  const std::vector<uint8_t> huge = ReadBytes(CSB_FUZZ_CORPUS "/lcm_operator_command_t/regression-huge-path-count");
  ASSERT_FALSE(huge.empty());
  PublishRaw(channel::kOperatorCommand, huge);
  std::vector<uint8_t> negative = Encode(Stand(1));
  const size_t count_offset = negative.size() - 4;  // num_path_points is the last field when there is no path
  negative[count_offset] = negative[count_offset + 1] = negative[count_offset + 2] = negative[count_offset + 3] = 0xff;
  PublishRaw(channel::kOperatorCommand, negative);
  // The good command asks a damping controller to stand: judged on the first state's arrival, it turns that
  // state's answer from damping into torques.
  const robot_state_t robot = StandingState(1);
  const board_state_t board = BoardStateOf(1);
  PublishRaw(channel::kOperatorCommand, Encode(Stand(robot.utime)));
  // The commands are taken before the state is sent: over mpudpm each channel has its own socket, and LCM reads
  // them in an order of its own.
  ASSERT_EQ(node.Run(0.1), 0);
  std::vector<motor_command_t> commands;
  CheckedSubscription<motor_command_t> sub(&probe_, channel::kMotorCommand,
                                           [&commands](const motor_command_t& c) { commands.push_back(c); });
  probe_.publish(channel::kBoardState, &board);
  probe_.publish(channel::kRobotState, &robot);
  RunNode(&node);
  EXPECT_EQ(Counter("operator_commands_undecodable"), 2);
  EXPECT_EQ(Counter("operator_commands_rejected"), 0);
  ASSERT_FALSE(commands.empty()) << "no answer to the state";
  EXPECT_EQ(commands[0].sample_seq, 1);
  EXPECT_EQ(commands[0].mode, +motor_command_t::MODE_TORQUE) << "the good command was not taken";
}

// Malformed, out-of-range, stale and reordered commands are each refused and counted by their reason.
TEST_F(ControllerNodeTest, MalformedStaleAndReorderedOperatorCommandsAreCounted) {
  ASSERT_TRUE(lcm_.good() && probe_.good());
  ControllerNode node(&lcm_, config_, operator_command_t::MODE_DAMPING);
  robot_state_t state{};
  state.utime = 10'000'000;
  state.pelvis_orientation[0] = 1.0;
  probe_.publish(channel::kRobotState, &state);  // the controller's clock: 10 s

  std::vector<operator_command_t> invalid(4, Stand(10'000'000));
  invalid[0].desired_speed = std::numeric_limits<double>::quiet_NaN();
  invalid[1].desired_speed = 20.0;
  invalid[2].mode = 9;
  invalid[3].desired_heading = 1e300;
  for (const auto& c : invalid) probe_.publish(channel::kOperatorCommand, &c);
  const operator_command_t stale = Stand(10'000'000 - 2'000'000), future = Stand(10'000'000 + 2'000'000);
  probe_.publish(channel::kOperatorCommand, &stale);
  probe_.publish(channel::kOperatorCommand, &future);
  const operator_command_t current = Stand(10'000'000), older = Stand(9'990'000);
  probe_.publish(channel::kOperatorCommand, &current);
  probe_.publish(channel::kOperatorCommand, &older);
  RunNode(&node);
  EXPECT_EQ(Counter("operator_commands_invalid"), 4);
  EXPECT_EQ(Counter("operator_commands_stale"), 2);
  EXPECT_EQ(Counter("operator_commands_out_of_order"), 1);
  EXPECT_EQ(Counter("operator_commands_rejected"), 7);
}

// The commands a fresh controller (standing) sends for samples 1..n published with each board state before
// (board_first) or after its robot state.
std::vector<motor_command_t> CommandsFor(const ControllerConfig& config, int n, bool board_first) {
  csb::Lcm lcm(channel::kDefaultLcmUrl), probe(channel::kDefaultLcmUrl);
  EXPECT_TRUE(lcm.good() && probe.good());
  std::vector<motor_command_t> commands;
  CheckedSubscription<motor_command_t> sub(&probe, channel::kMotorCommand,
                                           [&commands](const motor_command_t& c) { commands.push_back(c); });
  ControllerNode node(&lcm, config, operator_command_t::MODE_STAND);
  for (int k = 1; k <= n; ++k) {
    const robot_state_t robot = StandingState(k);
    const board_state_t board = BoardStateOf(k);
    if (board_first) probe.publish(channel::kBoardState, &board);
    probe.publish(channel::kRobotState, &robot);
    if (!board_first) probe.publish(channel::kBoardState, &board);
  }
  EXPECT_EQ(node.Run(0.3), 0);
  for (int i = 0; i < 20; ++i) HandleAvailable(&probe, 5);
  return commands;
}

// Over one socket per channel the board state may come before or after its robot state; the commands must not
// depend on which. (Before the pairing, the robot-first order ticked each sample
// with the previous sample's board heading.) Damping after the last sample (the state goes stale) is not counted.
TEST_F(ControllerNodeTest, CommandsDoNotDependOnWhetherTheBoardStateCameFirst) {
  constexpr int kSamples = 20;
  std::vector<motor_command_t> robot_first = CommandsFor(config_, kSamples, false);
  std::vector<motor_command_t> board_first = CommandsFor(config_, kSamples, true);
  auto torque_commands = [](std::vector<motor_command_t>* c) {
    c->erase(std::remove_if(c->begin(), c->end(),
                            [](const motor_command_t& m) { return m.mode != motor_command_t::MODE_TORQUE; }),
             c->end());
  };
  torque_commands(&robot_first);
  torque_commands(&board_first);
  ASSERT_EQ(robot_first.size(), static_cast<size_t>(kSamples));
  ASSERT_EQ(board_first.size(), static_cast<size_t>(kSamples));
  double largest_torque = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    EXPECT_EQ(robot_first[i].sample_seq, i + 1);
    EXPECT_EQ(board_first[i].sample_seq, i + 1);
    for (int k = 0; k < kNumMotors; ++k) {
      EXPECT_EQ(robot_first[i].torque[k], board_first[i].torque[k]) << "sample " << i + 1 << " motor " << k;
      largest_torque = std::max(largest_torque, std::fabs(robot_first[i].torque[k]));
    }
  }
  EXPECT_GT(largest_torque, 1.0);  // the law acted on the states (a silent controller would pass the comparison)
}

// When the state stops (a dead estimator), the controller damps the motors itself, at the robot's rate, instead of
// going silent until the robot's 10 ms input timeout zeroes them; and not before stale_state_ms.
TEST_F(ControllerNodeTest, StaleStateIsAnsweredWithDampingCommands) {
  ASSERT_TRUE(lcm_.good() && probe_.good());
  std::vector<std::pair<int64_t, motor_command_t>> commands;
  CheckedSubscription<motor_command_t> sub(&probe_, channel::kMotorCommand, [&commands](const motor_command_t& c) {
    commands.emplace_back(MonotonicMicros(), c);
  });
  ControllerNode node(&lcm_, config_, operator_command_t::MODE_STAND);
  std::atomic<bool> done{false};
  std::thread loop([&node, &done] {
    EXPECT_EQ(node.Run(1.0), 0);
    done = true;
  });
  usleep(50'000);
  const robot_state_t robot = StandingState(7);
  const board_state_t board = BoardStateOf(7);
  probe_.publish(channel::kBoardState, &board);
  const int64_t published_us = MonotonicMicros();
  probe_.publish(channel::kRobotState, &robot);
  while (!done) HandleAvailable(&probe_, 1);
  loop.join();
  for (int i = 0; i < 20; ++i) HandleAvailable(&probe_, 5);

  ASSERT_GE(commands.size(), 2u);
  EXPECT_EQ(commands[0].second.mode, +motor_command_t::MODE_TORQUE);
  EXPECT_EQ(commands[0].second.sample_seq, 7);
  int damping = 0;
  for (size_t i = 1; i < commands.size(); ++i) {
    const motor_command_t& c = commands[i].second;
    EXPECT_EQ(c.mode, +motor_command_t::MODE_DAMPING);
    EXPECT_EQ(c.sample_seq, -1);  // answers no sample: a lockstep simulator never takes it for sample 7's answer
    for (int k = 0; k < kNumMotors; ++k) {
      EXPECT_EQ(c.torque[k], 0.0);
      EXPECT_EQ(c.damping[k], config_.safety.damping_gain);
    }
    damping += c.mode == motor_command_t::MODE_DAMPING;
  }
  ASSERT_GE(commands.size(), 2u);
  EXPECT_GE(1e-3 * static_cast<double>(commands[1].first - published_us), config_.safety.stale_state_ms);
  // About 0.9 s of stale state at 2 kHz is 1 800 commands; a machine loaded 20-fold (as the shared build machine
  // was) wakes the loop far less often, but still many times: silence gives none.
  EXPECT_GE(damping, 20);
  ASSERT_FALSE(status_.counter_name.empty()) << "no status from the controller";
  // Its last status, at the end of its run, counts them too (loopback multicast may drop a few on a busy machine).
  EXPECT_GE(Counter("stale_state_damping_commands"), damping);
}

// A lockstep simulator resends a sample nobody answered within 200 ms, and the estimator restamps its estimate for
// it: the controller must not tick that sample twice (its ride planner would step once more than the simulation,
// and the run would depend on the machine's speed), but answers the last one again with the same command (its
// answer may be what was lost). A count far behind is a restarted robot side: ticked.
TEST_F(ControllerNodeTest, ASampleIsTickedOnceHoweverOftenItComes) {
  ASSERT_TRUE(lcm_.good() && probe_.good());
  std::vector<motor_command_t> commands;
  CheckedSubscription<motor_command_t> sub(&probe_, channel::kMotorCommand,
                                           [&commands](const motor_command_t& c) { commands.push_back(c); });
  ControllerNode node(&lcm_, config_, operator_command_t::MODE_STAND);
  for (int64_t seq : {5000, 5001, 5001, 5000, 10}) {  // a repeat, an older one, then a restarted count
    const board_state_t board = BoardStateOf(seq);
    const robot_state_t robot = StandingState(seq);
    probe_.publish(channel::kBoardState, &board);
    probe_.publish(channel::kRobotState, &robot);
  }
  RunNode(&node);
  std::vector<motor_command_t> torque;
  for (const auto& c : commands)
    if (c.mode == motor_command_t::MODE_TORQUE) torque.push_back(c);
  std::vector<int64_t> answered;
  for (const auto& c : torque) answered.push_back(c.sample_seq);
  ASSERT_EQ(answered, (std::vector<int64_t>{5000, 5001, 5001, 10}));
  EXPECT_EQ(torque[2].command_seq, torque[1].command_seq) << "sample 5001 ticked again, not answered again";
  for (int k = 0; k < kNumMotors; ++k) EXPECT_EQ(torque[2].torque[k], torque[1].torque[k]);
  EXPECT_EQ(Counter("robot_states_repeated"), 2);
  EXPECT_EQ(Counter("answers_resent"), 1);  // the older one (5000) is not the last answer: not answered
}

// The horizon in use follows the transport delay carried on the states, and the status shows it; states that carry
// none are ticked on the configured delay and counted so.
TEST_F(ControllerNodeTest, ThePredictionHorizonFollowsTheMeasuredTransportDelay) {
  ASSERT_TRUE(lcm_.good() && probe_.good());
  ControllerNode node(&lcm_, config_, operator_command_t::MODE_STAND);
  for (int64_t seq = 1; seq <= 6; ++seq) {
    robot_state_t robot = StandingState(seq);
    robot.transport_delay_measured = seq > 2;  // the first two before the bridge measured anything
    robot.transport_delay_us = 2750;
    const board_state_t board = BoardStateOf(seq);
    probe_.publish(channel::kBoardState, &board);
    probe_.publish(channel::kRobotState, &robot);
  }
  RunNode(&node);
  EXPECT_EQ(Counter("ticks"), 6);
  EXPECT_EQ(Counter("ticks_on_configured_transport_delay"), 2);
  EXPECT_EQ(Counter("prediction_horizon_us"),
            std::llround(1e3 * config_.delay_compensation.actuation_delay_ms) + 2750);
}

}  // namespace
}  // namespace csb::controller
