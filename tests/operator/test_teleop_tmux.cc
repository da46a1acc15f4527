// The teleop binary in a real terminal (a private tmux server inside the test's network namespace): keys sent with
// tmux send-keys change the operator_command_t it publishes, and the pane shows the live status line.
#include <unistd.h>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include <csb/board_state_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process_status_t.hpp>

#include "csb/channels.h"

namespace {

using csb::operator_command_t;

std::string Capture(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 512> buf;
    while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    pclose(pipe);
  }
  return out;
}

class TeleopInTmux : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("tmux -V > /dev/null 2>&1") != 0) GTEST_SKIP() << "tmux is not installed (tools/setup)";
    ASSERT_TRUE(lcm_.good());
    lcm_.subscribe(csb::channel::kOperatorCommand, &TeleopInTmux::OnCommand, this);
    const std::string cmd = Tmux() + " new-session -d -s teleop -x 220 -y 8 '" + TELEOP_BINARY + " --lcm-url " +
                            csb::channel::kDefaultLcmUrl + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    started_ = true;
    stack_ = std::thread([this] { PlayStack(); });
  }
  void TearDown() override {
    stop_ = true;
    if (stack_.joinable()) stack_.join();
    if (started_) std::system((Tmux() + " kill-server > /dev/null 2>&1").c_str());
  }
  // The stack's side (board state, heartbeats) at 100 Hz from a thread of its own, so that the slow tmux calls of
  // a loaded machine never make the processes look silent.
  void PlayStack() {
    csb::Lcm lcm(csb::channel::kDefaultLcmUrl);
    // The teleop runs a while before the estimator's first board state, as it may in the field.
    for (int i = 0; i < 50 && !stop_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    int64_t utime = 1000000;
    while (!stop_) {
      csb::board_state_t board{};
      board.utime = (utime += 10000);
      board.x = 1.5;
      board.y = -2.0;
      board.theta = 0.7;
      board.speed = 0.31;
      lcm.publish(csb::channel::kBoardState, &board);
      utime_ = utime;
      for (const char* name : {"controller", "estimator", "sim_bridge"}) {
        csb::process_status_t s{};
        s.process = name;
        s.state = csb::process_status_t::STATE_OK;
        s.detail = "ok";
        if (std::string(name) == "controller") {
          std::lock_guard<std::mutex> lock(mutex_);
          s.state = controller_state_;
          s.detail = controller_detail_;
        }
        lcm.publish(std::string("STATUS_") + name, &s);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  void SetController(int8_t state, const std::string& detail) {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_state_ = state;
    controller_detail_ = detail;
  }
  std::string Tmux() const { return "tmux -L csb-teleop-" + std::to_string(getpid()); }
  void Keys(const std::string& keys) { ASSERT_EQ(std::system((Tmux() + " send-keys -t teleop " + keys).c_str()), 0); }
  std::string Pane() { return Capture(Tmux() + " capture-pane -p -t teleop"); }
  bool SessionAlive() { return std::system((Tmux() + " has-session -t teleop > /dev/null 2>&1").c_str()) == 0; }

  void OnCommand(const lcm::ReceiveBuffer*, const std::string&, const operator_command_t* c) {
    last_ = *c;
    ++commands_;
    // The controller judges a command on the estimator's clock: one stamped on any other is refused. (Not against
    // the newest board state's time: commands pile up while a slow tmux call holds this thread.)
    if (c->utime < 1000000 || c->utime > utime_.load() + 1000000) ++off_clock_;
  }
  // Collects the teleop's commands for `seconds`.
  void Run(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) lcm_.handleTimeout(10);
  }

  csb::Lcm lcm_{csb::channel::kDefaultLcmUrl};
  bool started_ = false;
  operator_command_t last_{};
  int commands_ = 0, off_clock_ = 0;
  std::atomic<int64_t> utime_{1000000};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  int8_t controller_state_ = csb::process_status_t::STATE_OK;
  std::string controller_detail_ = "stand";
  std::thread stack_;
};

TEST_F(TeleopInTmux, KeysChangeThePublishedCommandAndTheStatusLineShowsTheStack) {
  for (int i = 0; i < 30 && commands_ <= 10; ++i) Run(0.1);  // tmux and the teleop start (slowly on a loaded machine)
  ASSERT_GT(commands_, 10) << "no commands at 50 Hz\n" << Pane();
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND);

  Keys("3 Up Up Up Left");
  Run(0.4);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_RIDE) << Pane();
  EXPECT_NEAR(last_.desired_speed, 0.15, 1e-9);
  EXPECT_NEAR(last_.desired_heading_rate, 0.05, 1e-9);
  EXPECT_GT(last_.desired_heading, 0.7) << "turning left from the board's heading";
  EXPECT_LT(last_.desired_heading, 0.7 + 0.05 * 3.0) << "integrated at 0.05 rad/s, not jumped";
  EXPECT_EQ(last_.num_path_points, 0) << "turning: the heading loop's";
  EXPECT_NEAR(static_cast<double>(last_.utime), static_cast<double>(utime_.load()), 50000.0) << "the estimator's clock";
  EXPECT_TRUE(last_.lean);

  Keys("w d d l");
  Run(0.3);
  EXPECT_NEAR(last_.desired_speed, 0.2, 1e-9);
  EXPECT_NEAR(last_.desired_heading_rate, -0.05, 1e-9);
  EXPECT_FALSE(last_.lean);
  std::string pane = Pane();
  EXPECT_NE(pane.find("RIDE 0.20 m/s turn -0.05 rad/s lean off"), std::string::npos) << pane;
  EXPECT_NE(pane.find("board 0.31 m/s heading 40.1 deg"), std::string::npos) << pane;
  EXPECT_NE(pane.find("controller ok (stand)"), std::string::npos) << pane;
  EXPECT_NE(pane.find("faults: none"), std::string::npos) << pane;

  Keys("Space");
  Run(0.3);
  EXPECT_EQ(last_.desired_speed, 0.0);
  EXPECT_EQ(last_.desired_heading_rate, 0.0);
  // No turn: a straight course through the board's position (BOARD_STATE x, y) along the desired heading.
  ASSERT_EQ(last_.num_path_points, 2);
  EXPECT_EQ(last_.path_x[0], 1.5);
  EXPECT_EQ(last_.path_y[0], -2.0);
  EXPECT_NEAR(std::atan2(last_.path_y[1] - last_.path_y[0], last_.path_x[1] - last_.path_x[0]),
              last_.desired_heading, 1e-9);
  Keys("1");
  Run(0.3);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_DAMPING);

  SetController(csb::process_status_t::STATE_FAULT, "tilt 31 deg");
  Run(0.4);
  pane = Pane();
  EXPECT_NE(pane.find("faults: controller: tilt 31 deg"), std::string::npos) << pane;

  Keys("2");
  Run(0.3);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND);
  Keys("3 q");
  Run(0.5);
  EXPECT_EQ(last_.mode, +operator_command_t::MODE_STAND) << "quitting stands the robot";
  for (int i = 0; i < 30 && SessionAlive(); ++i) Run(0.1);
  EXPECT_FALSE(SessionAlive()) << "q ends the program";
  EXPECT_EQ(off_clock_, 0) << "commands stamped off the estimator's clock (before its first board state)";
}

}  // namespace
