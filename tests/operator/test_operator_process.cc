// The operator binary in a private network namespace: robot_output_t with radio channels in, operator_command_t
// out, as the controller would receive it; a bad config exits with 2.
#include <signal.h>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <csb/board_state_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process_status_t.hpp>
#include <csb/robot_output_t.hpp>

#include "csb/channels.h"
#include "csb/process/child_process.h"

namespace {

using csb::operator_command_t;

class OperatorProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(lcm_.good());
    lcm_.subscribe(csb::channel::kOperatorCommand, &OperatorProcess::OnCommand, this);
    lcm_.subscribe("STATUS_operator", &OperatorProcess::OnStatus, this);
    output_.radio_signal_good = true;
    output_.radio_channel[8] = 1.0;
  }
  void OnCommand(const lcm::ReceiveBuffer*, const std::string&, const operator_command_t* c) {
    last_ = *c;
    ++commands_;
    // The controller judges a command on the robot's clock: one stamped on any other is refused.
    if (c->utime < 5000000 || c->utime > output_.utime + 2000000) ++off_clock_;
  }
  void OnStatus(const lcm::ReceiveBuffer*, const std::string&, const csb::process_status_t* s) { detail_ = s->detail; }

  // Streams robot samples (and a board state) for `seconds` at about 1 kHz while collecting the commands.
  void Stream(double seconds, bool robot = true) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (robot) {
        // The bridge stamps its samples with its monotonic clock: wall time here too.
        output_.utime = 5000000 + std::chrono::duration_cast<std::chrono::microseconds>(
                                      std::chrono::steady_clock::now() - start_).count();
        ++output_.seq;
        lcm_.publish(csb::channel::kRobotOutput, &output_);
        csb::board_state_t board{};
        board.utime = output_.utime;
        board.x = 0.4;
        board.y = -0.7;
        board.theta = 1.5;
        lcm_.publish(csb::channel::kBoardState, &board);
      }
      while (lcm_.handleTimeout(1) > 0) {
      }
    }
  }

  csb::Lcm lcm_{csb::channel::kDefaultLcmUrl};
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  csb::robot_output_t output_{};
  operator_command_t last_{};
  int commands_ = 0, off_clock_ = 0;
  std::string detail_;
};

TEST_F(OperatorProcess, TheRadioDrivesTheCommandsAndLosingItStands) {
  csb::process::ChildProcess op({OPERATOR_BINARY, "--lcm-url", csb::channel::kDefaultLcmUrl});
  ASSERT_TRUE(op.started());
  output_.utime = 5000000;
  // Running (its status says the robot is silent) but not yet heard from the robot: nothing to stamp a command with.
  for (int i = 0; i < 50 && detail_ != "no robot output"; ++i) Stream(0.1, /*robot=*/false);
  ASSERT_EQ(detail_, "no robot output");
  Stream(0.3, /*robot=*/false);
  EXPECT_EQ(commands_, 0) << "before the robot's first sample there is no clock to stamp a command with";
  // The process starts (slowly on a loaded machine) and must see the switch at stand before a ride is allowed.
  for (int i = 0; i < 50 && (commands_ <= 10 || detail_ != "radio: stand"); ++i) Stream(0.1);
  ASSERT_GT(commands_, 10) << "no commands at 50 Hz";
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND) << "switch centred";
  EXPECT_NEAR(static_cast<double>(last_.utime), static_cast<double>(output_.utime), 100000.0)
      << "stamped with the robot's clock";

  output_.radio_channel[6] = 1.0;  // ride
  output_.radio_channel[0] = 1.0;  // full stick
  output_.radio_channel[4] = 1.0;  // knob up
  for (int i = 0; i < 30 && (last_.mode != operator_command_t::MODE_RIDE || last_.desired_speed < 0.1); ++i)
    Stream(0.1);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_RIDE);
  EXPECT_NEAR(last_.desired_heading, 1.5, 1e-9) << "rides on from the board's heading";
  ASSERT_EQ(last_.num_path_points, 2) << "the turn stick centred: the course held";
  EXPECT_EQ(last_.path_x[0], 0.4);
  EXPECT_EQ(last_.path_y[0], -0.7);
  EXPECT_GE(last_.desired_speed, 0.1);
  EXPECT_LT(last_.desired_speed, 0.8) << "ramping at 0.25 m/s^2, not stepped to the 1 m/s limit";
  EXPECT_EQ(detail_, "radio: ride");

  output_.radio_signal_good = false;
  Stream(0.3);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(last_.desired_speed, 0.0);
  EXPECT_EQ(detail_, "radio signal lost");

  output_.radio_signal_good = true;
  output_.radio_channel[6] = -1.0;  // damping
  Stream(0.3);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_DAMPING);
  Stream(0.4, /*robot=*/false);  // hw_bridge gone: stand after 0.1 s
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(detail_, "no robot output");

  const int before = commands_;
  op.Signal(SIGTERM);
  EXPECT_EQ(op.Wait(5.0), 0);
  Stream(0.1, false);
  EXPECT_GE(commands_, before) << "a last stand on the way out";
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(off_clock_, 0) << "commands stamped off the robot's clock";
}

TEST(OperatorFlags, ABadConfigExitsWith2) {
  csb::process::ChildProcess missing({OPERATOR_BINARY, "--config", "/nonexistent/operator.yaml"});
  EXPECT_EQ(missing.Wait(10.0), 2);
  csb::process::ChildProcess bad_flag({OPERATOR_BINARY, "--rate", "7"});
  EXPECT_EQ(bad_flag.Wait(10.0), 2);
}

}  // namespace
