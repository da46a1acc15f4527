// What a user does first, end to end: `tools/launch sim` (the estimator, the controller standing, sim_bridge at the
// 2 kHz wall clock, the LCM logger), then tools/teleop in a terminal (a private tmux server): 3 for ride and the
// up arrow for speed must set the board rolling, space and 2 bring it back to stand, and Ctrl-C on the launcher
// must put the controller in damping before anything stops, stop the processes in reverse order and exit 0.
// Inside the test's own network namespace; judged on the simulator's ground truth (what the viewer shows).
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include <csb/ground_truth_t.hpp>
#include <csb/motor_command_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process_status_t.hpp>

#include "csb/channels.h"
#include "csb/lcm_util/checked_subscription.h"
#include "csb/monotonic_clock.h"
#include "csb/process/child_process.h"
#include "temp_path.h"

namespace {

constexpr double kStartSeconds = 60;       // the launcher's start-up: each process waits for the one before
constexpr double kRideWithinSeconds = 15;  // from the keys to a board speed above kRideSpeed
constexpr double kRideSpeed = 0.2;         // m/s, ground truth
constexpr double kFallDrop = 0.3;          // pelvis this far below its standing height: fallen (the scenarios' rule)

// What the stack does, as seen on LCM from a thread of its own (the slow tmux calls do not starve it).
class StackObserver {
 public:
  StackObserver() : thread_([this] { Listen(); }) {}
  ~StackObserver() {
    stop_ = true;
    thread_.join();
  }
  double board_speed() const { return board_speed_; }
  double pelvis_z() const { return pelvis_z_; }
  int64_t truths() const { return truths_; }
  int8_t operator_mode() const { return operator_mode_; }
  // The controller's own account (its heartbeat): operator commands it refused as invalid, and whether it went to
  // damping on an operator's command (not for want of robot states once the simulator stopped).
  int64_t invalid_operator_commands() const { return invalid_operator_commands_; }
  bool damped_on_command() const { return damped_on_command_; }
  // From since_us on, the wall time (MonotonicMicros) of the first damping motor command is kept.
  void WatchDampingFrom(int64_t since_us) {
    std::lock_guard<std::mutex> lock(mutex_);
    damping_since_us_ = since_us;
    first_damping_us_ = -1;
  }
  int64_t first_damping_us() {
    std::lock_guard<std::mutex> lock(mutex_);
    return first_damping_us_;
  }

 private:
  void Listen() {
    csb::Lcm lcm(csb::channel::kDefaultLcmUrl);
    lcm.subscribe(csb::channel::kGroundTruth, &StackObserver::OnTruth, this);
    lcm.subscribe(csb::channel::kMotorCommand, &StackObserver::OnMotorCommand, this);
    lcm.subscribe(csb::channel::kOperatorCommand, &StackObserver::OnOperatorCommand, this);
    lcm.subscribe(std::string(csb::channel::kStatusPrefix) + "controller", &StackObserver::OnControllerStatus, this);
    while (!stop_) lcm.handleTimeout(20);
  }
  void OnTruth(const lcm::ReceiveBuffer*, const std::string&, const csb::ground_truth_t* t) {
    board_speed_ = std::hypot(t->board_velocity[0], t->board_velocity[1]);
    pelvis_z_ = t->pelvis_position[2];
    ++truths_;
  }
  void OnMotorCommand(const lcm::ReceiveBuffer*, const std::string&, const csb::motor_command_t* c) {
    if (c->mode != csb::motor_command_t::MODE_DAMPING) return;
    const int64_t now = csb::MonotonicMicros();
    std::lock_guard<std::mutex> lock(mutex_);
    if (damping_since_us_ >= 0 && now >= damping_since_us_ && first_damping_us_ < 0) first_damping_us_ = now;
  }
  void OnOperatorCommand(const lcm::ReceiveBuffer*, const std::string&, const csb::operator_command_t* c) {
    operator_mode_ = c->mode;
  }
  void OnControllerStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    csb::process_status_t s;
    if (!csb::CheckedDecode(rbuf->data, static_cast<int>(rbuf->data_size), &s)) return;
    if (s.state == csb::process_status_t::STATE_DAMPING && s.detail == "operator: damping") damped_on_command_ = true;
    for (int i = 0; i < s.num_counters; ++i)
      if (s.counter_name[i] == "operator_commands_invalid") invalid_operator_commands_ = s.counter_value[i];
  }

  std::atomic<bool> stop_{false};
  std::atomic<double> board_speed_{0}, pelvis_z_{0};
  std::atomic<int64_t> truths_{0};
  std::atomic<int8_t> operator_mode_{-1};
  std::atomic<int64_t> invalid_operator_commands_{0};
  std::atomic<bool> damped_on_command_{false};
  std::mutex mutex_;
  int64_t damping_since_us_ = -1, first_damping_us_ = -1;
  std::thread thread_;
};

std::string Tmux() { return "tmux -L csb-launch-ride-" + std::to_string(getpid()); }
void Keys(const std::string& keys) { ASSERT_EQ(std::system((Tmux() + " send-keys -t teleop " + keys).c_str()), 0); }
std::string Pane() {
  std::string out;
  if (FILE* pipe = popen((Tmux() + " capture-pane -p -t teleop").c_str(), "r")) {
    std::array<char, 512> buf;
    while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    pclose(pipe);
  }
  return out;
}
void Sleep(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }
double Since(int64_t start_us) { return (csb::MonotonicMicros() - start_us) * 1e-6; }

// Position of `text` in `log` at or after `from`; npos when absent.
size_t Find(const std::string& log, const std::string& text, size_t from = 0) { return log.find(text, from); }

TEST(LaunchSimRide, TeleopKeysRideTheBoardThenCtrlCStopsTheStackInReverseOrderFromDamping) {
  if (std::system("tmux -V > /dev/null 2>&1") != 0) GTEST_SKIP() << "tmux is not installed (tools/setup)";
  const std::string dir = csb::test::TempPath("launch_sim_ride");
  ASSERT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  const std::string launch_log = dir + "/launch.log";
  StackObserver stack;
  csb::process::ChildProcess launch(
      {"/usr/bin/env", "CSB_BUILD_DIR=" CSB_BUILD_DIR, LAUNCH_SCRIPT, "sim", "--out", dir + "/run"}, launch_log);
  ASSERT_TRUE(launch.started()) << "exec failed: " << launch.exec_error();

  // Up when the launcher says so and the simulated Cassie has stood for a second.
  const int64_t start_us = csb::MonotonicMicros();
  while (Since(start_us) < kStartSeconds && launch.Running() &&
         csb::process::ReadFile(launch_log).find("all started") == std::string::npos)
    Sleep(0.1);
  ASSERT_NE(csb::process::ReadFile(launch_log).find("all started"), std::string::npos)
      << "the launcher did not start the stack\n" << csb::process::ReadFile(launch_log);
  Sleep(1.0);
  ASSERT_GT(stack.truths(), 0) << "no ground truth from sim_bridge\n" << csb::process::ReadFile(launch_log);
  const double standing_z = stack.pelvis_z();
  ASSERT_GT(standing_z, 0.8) << "Cassie is not standing on the board before the ride";

  const std::string teleop = std::string(TELEOP_BINARY) + " --lcm-url " + csb::channel::kDefaultLcmUrl;
  ASSERT_EQ(std::system((Tmux() + " new-session -d -s teleop -x 220 -y 8 '" + teleop + "'").c_str()), 0);
  for (int i = 0; i < 50 && stack.operator_mode() < 0; ++i) Sleep(0.1);
  ASSERT_EQ(stack.operator_mode(), +csb::operator_command_t::MODE_STAND) << "the teleop does not publish\n" << Pane();

  Keys("3 Up Up Up Up Up Up Up Up");  // ride at 0.4 m/s
  const int64_t keys_us = csb::MonotonicMicros();
  double max_speed = 0, min_z = standing_z;
  while (Since(keys_us) < kRideWithinSeconds && max_speed <= kRideSpeed) {
    Sleep(0.05);
    max_speed = std::max(max_speed, stack.board_speed());
    min_z = std::min(min_z, stack.pelvis_z());
  }
  const double ride_s = Since(keys_us);
  std::printf("launch sim ride: board above %.2f m/s %.1f s after the keys (max %.3f m/s), pelvis %.3f m at the "
              "start, lowest %.3f m\n", kRideSpeed, ride_s, max_speed, standing_z, min_z);
  EXPECT_EQ(stack.operator_mode(), +csb::operator_command_t::MODE_RIDE) << Pane();
  EXPECT_GT(max_speed, kRideSpeed) << "the board did not roll within " << kRideWithinSeconds << " s\n" << Pane();
  EXPECT_GT(min_z, standing_z - kFallDrop) << "Cassie fell while riding";

  Keys("Space");
  Sleep(1.0);
  Keys("2");
  Sleep(3.0);
  min_z = std::min(min_z, stack.pelvis_z());
  std::printf("launch sim ride: board %.3f m/s 3 s after stand, pelvis %.3f m\n", stack.board_speed(),
              stack.pelvis_z());
  EXPECT_EQ(stack.operator_mode(), +csb::operator_command_t::MODE_STAND) << Pane();
  EXPECT_GT(stack.pelvis_z(), standing_z - kFallDrop) << "Cassie fell after the stand key";
  // Every command of the ride and the stand was the controller's to take: a command it refuses as invalid (a held
  // course's path left over in a command without one) leaves the robot to the operator timeout.
  EXPECT_EQ(stack.invalid_operator_commands(), 0) << "the controller refused the teleop's commands";
  std::system((Tmux() + " kill-server > /dev/null 2>&1").c_str());

  // Ctrl-C: damping commands first, then the processes in reverse order of their start.
  const int64_t interrupt_us = csb::MonotonicMicros();
  stack.WatchDampingFrom(interrupt_us);
  launch.Signal(SIGINT);
  const int code = launch.Wait(30);
  const std::string log = csb::process::ReadFile(launch_log);
  EXPECT_EQ(code, 0) << log;
  const int64_t damping_us = stack.first_damping_us();
  ASSERT_GE(damping_us, 0) << "no damping motor command after Ctrl-C\n" << log;
  EXPECT_TRUE(stack.damped_on_command()) << "the controller damped only when the simulator's states stopped, not on "
                                            "the launcher's command\n" << log;
  std::printf("launch sim ride: Ctrl-C -> first damping motor command %.1f ms\n", (damping_us - interrupt_us) * 1e-3);
  const size_t damping = Find(log, "controller to damping");
  const size_t sim = Find(log, "stopped sim_bridge");
  const size_t controller = Find(log, "stopped controller");
  const size_t estimator = Find(log, "stopped estimator");
  const size_t logger = Find(log, "stopped lcm_logger");
  ASSERT_NE(damping, std::string::npos) << log;
  EXPECT_LT(damping, sim) << log;
  EXPECT_LT(sim, controller) << log;
  EXPECT_LT(controller, estimator) << log;
  EXPECT_LT(estimator, logger) << log;
  EXPECT_EQ(Find(log, "killed"), std::string::npos) << "a process ignored SIGTERM\n" << log;
  struct stat lcm_log {};
  EXPECT_EQ(stat((dir + "/run/run.lcmlog").c_str(), &lcm_log), 0);
  EXPECT_GT(lcm_log.st_size, 100000) << "the LCM logger recorded (almost) nothing";
  if (!HasFailure()) std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
