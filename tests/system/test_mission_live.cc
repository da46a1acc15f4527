// tools/mission against a running simulation-in-the-loop stack, as a user would run it: sim_bridge (lockstep, sensor
// noise), the real estimator and the controller (standing until told to ride) are started here, then `mission SPEC`
// plays the spec's ride and exits 0 leaving Cassie standing; a second mission is stopped with Ctrl-C (SIGINT) and
// must send stand. The board's motion is read from the simulator's ground truth. Runs in its own network namespace.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <csb/channels.h>
#include <csb/ground_truth_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process/child_process.h>
#include <csb/process_status_t.hpp>

#include "temp_path.h"

namespace csb {
namespace {

using Clock = std::chrono::steady_clock;

class MissionLive : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(lcm_.good());
    lcm_.subscribe(channel::kGroundTruth, &MissionLive::OnTruth, this);
    lcm_.subscribe(channel::kOperatorCommand, &MissionLive::OnCommand, this);
    // By name: over mpudpm a regex subscriber hears a channel only once its publisher's channel map has come.
    for (const char* process : {"controller", "estimator"})
      lcm_.subscribe(std::string(channel::kStatusPrefix) + process, &MissionLive::OnStatus, this);
  }
  void OnTruth(const lcm::ReceiveBuffer*, const std::string&, const ground_truth_t* t) { truth_ = *t, ++truths_; }
  void OnCommand(const lcm::ReceiveBuffer*, const std::string&, const operator_command_t* c) {
    last_command_ = *c;
    ++commands_;
  }
  void OnStatus(const lcm::ReceiveBuffer*, const std::string& channel, const process_status_t*) {
    if (channel == "STATUS_controller") controller_up_ = true;
    if (channel == "STATUS_estimator") estimator_up_ = true;
  }
  // Handles messages for up to `seconds` of wall time, or until `done` says so.
  template <typename Done>
  void HandleUntil(double seconds, Done done) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end && !done()) lcm_.handleTimeout(10);
  }
  // Handles what a process sent before it exited: a test starved of CPU beside a loaded machine may still hold its
  // last datagrams (the mission's stand commands) unhandled when the process is gone.
  void DrainSent() { HandleUntil(0.5, [] { return false; }); }
  std::string File(const std::string& tag) const {
    return csb::test::TempPath("mission_live_" + tag);
  }
  std::string WriteSpec(const std::string& tag, const std::string& text) const {
    const std::string path = File(tag) + ".yaml";
    std::ofstream(path) << text;
    return path;
  }
  // The board's centre (x, y) and the pelvis height, from the simulator.
  double board_x() const { return truth_.board_planar[0]; }
  double board_y() const { return truth_.board_planar[1]; }
  double pelvis_height() const { return truth_.pelvis_position[2] - truth_.board_position[2]; }

  csb::Lcm lcm_{channel::kDefaultLcmUrl};
  ground_truth_t truth_{};
  operator_command_t last_command_{};
  int64_t truths_ = 0, commands_ = 0;
  bool controller_up_ = false, estimator_up_ = false;
};

TEST_F(MissionLive, RidesTheSpecThenStandsOnCtrlC) {
  process::ChildProcess estimator({CSB_ESTIMATOR}, File("estimator") + ".log");
  process::ChildProcess controller({CSB_CONTROLLER, "--config", CSB_CONTROLLER_CONFIG, "--mode", "stand"},
                                   File("controller") + ".log");
  HandleUntil(20, [&] { return controller_up_ && estimator_up_; });
  ASSERT_TRUE(controller_up_ && estimator_up_) << process::ReadFile(File("controller") + ".log");
  process::ChildProcess sim({CSB_SIM_BRIDGE, "--lockstep", "--duration", "40", "--seed", "3"},
                            File("sim_bridge") + ".log");
  HandleUntil(20, [&] { return truth_.utime > 1'000'000; });  // a second standing on the board
  ASSERT_GT(truth_.utime, 1'000'000) << process::ReadFile(File("sim_bridge") + ".log");
  const double x0 = board_x(), y0 = board_y(), t0 = truth_.utime * 1e-6, standing = pelvis_height();

  // Ride along +y (the scene's heading) at 0.5 m/s for 8 s of the board's clock, then stand.
  const std::string ride = WriteSpec("ride", "name: live\nduration: 8\nspeed: 0.5\n");
  process::ChildProcess mission({CSB_MISSION, ride}, File("mission") + ".log");
  double max_abs_x = 0;
  HandleUntil(60, [&] {
    max_abs_x = std::max(max_abs_x, std::fabs(board_x() - x0));
    return !mission.Running();
  });
  const int rc = mission.Wait(1);
  DrainSent();
  const std::string log = process::ReadFile(File("mission") + ".log");
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("standing"), std::string::npos) << log;
  const double ridden = board_y() - y0;
  std::printf("mission: %.2f m along +y in %.1f s, %.3f m sideways at most, t = %.1f s\n", ridden,
              truth_.utime * 1e-6 - t0, max_abs_x, truth_.utime * 1e-6);
  // From rest the gait reaches 0.5 m/s in about 5 s (system.envelope.RisesToHalfAMetrePerSecondWithinTenSeconds):
  // over 8 s that is well over a metre, straight ahead.
  EXPECT_GT(ridden, 1.0);
  EXPECT_LT(max_abs_x, 0.3);
  EXPECT_EQ(last_command_.mode, +operator_command_t::MODE_STAND) << "the mission ended on stand";
  EXPECT_GT(pelvis_height(), standing - 0.3) << "Cassie stays up on the board (the runner's fall criterion)";

  // A long mission, stopped with Ctrl-C after it has ridden for a while: it stands the robot and exits 0.
  const std::string endless = WriteSpec("endless", "name: endless\nduration: 600\nspeed: 0.5\n");
  process::ChildProcess stopped({CSB_MISSION, endless}, File("stopped") + ".log");
  const int64_t commands_before = commands_;
  HandleUntil(20, [&] {
    return commands_ > commands_before + 50 && last_command_.mode == operator_command_t::MODE_RIDE;
  });
  ASSERT_EQ(last_command_.mode, +operator_command_t::MODE_RIDE) << process::ReadFile(File("stopped") + ".log");
  stopped.Signal(SIGINT);
  HandleUntil(10, [&] { return !stopped.Running(); });
  const int stopped_rc = stopped.Wait(1);
  DrainSent();
  const std::string stopped_log = process::ReadFile(File("stopped") + ".log");
  EXPECT_EQ(stopped_rc, 0) << stopped_log;
  EXPECT_NE(stopped_log.find("stopped by the operator"), std::string::npos) << stopped_log;
  EXPECT_EQ(last_command_.mode, +operator_command_t::MODE_STAND) << "Ctrl-C sends stand";
  EXPECT_TRUE(sim.Running()) << "the stack runs on after the mission";
  for (process::ChildProcess* p : {&sim, &controller, &estimator}) p->Signal(SIGINT);
  for (process::ChildProcess* p : {&sim, &controller, &estimator}) p->Wait(5);
}

}  // namespace
}  // namespace csb
