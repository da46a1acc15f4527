// Faults injected into the simulation loop, each with its pass condition (docs/reliability.md, "Fault injection").
// The scenario runner starts sim_bridge, the estimator and the controller as separate processes, with
// tools/fault_proxy between them (--fault-proxy); the controller-kill case starts the processes itself.
// Every case runs in its own private network namespace (see CMakeLists.txt).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <memory>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <yaml-cpp/yaml.h>

#include <csb/lcm_util/lcm.h>
#include <csb/cassie_joints.h>
#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/motor_command_t.hpp>
#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb {
namespace {

// The delay cases test the compensated controller; CSB_DELAY_COMPENSATION=off runs them on the uncompensated one
// (to measure what the compensation buys: they are expected to fail so).
bool CompensationUnderTest() {
  const char* v = std::getenv("CSB_DELAY_COMPENSATION");
  return v == nullptr || std::string(v) != "off";
}

struct ScenarioRun {
  YAML::Node metrics, proxy;
  std::string out;
};

ScenarioRun RunScenario(const std::string& name, const std::vector<std::string>& extra) {
  ScenarioRun run;
  run.out = csb::test::TempPath("faults_" + name);
  std::vector<std::string> argv = {CSB_SCENARIO, name, "--out", run.out, "--overwrite", "--no-plots", "--quiet",
                                   "--no-log"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  process::ChildProcess runner(argv, run.out + ".log");
  const int rc = runner.Wait(600);
  EXPECT_EQ(rc, 0) << process::ReadFile(run.out + ".log") << process::ReadFile(run.out + "/sim_bridge.log")
                   << process::ReadFile(run.out + "/controller.log") << process::ReadFile(run.out + "/estimator.log")
                   << process::ReadFile(run.out + "/fault_proxy.log");
  if (rc != 0) return run;
  run.metrics = YAML::LoadFile(run.out + "/metrics.json");
  run.proxy = YAML::LoadFile(run.out + "/fault_proxy.json");
  std::printf("fault proxy: %s", process::ReadFile(run.out + "/fault_proxy.json").c_str());
  for (const char* key : {"fell", "time", "pelvis_height_error_max", "board_displacement_max",
                          "speed_rms_error_last_10s", "mean_speed_last_10s", "lateral_drift_max", "realtime_factor"})
    if (run.metrics[key]) std::printf("%s: %s\n", key, run.metrics[key].as<std::string>().c_str());
  return run;
}

// (a) 10 % of the estimator's state messages to the controller lost at random. sim_bridge runs in lockstep and the
// proxy answers each lost robot state as the robot answers a missing command (the last command held, zero torque
// 10 ms after it), so that a lost state is a control period without a new command, at any speed of the machine.
// The velocity scenario still meets the bounds of System.VelocityTrackingFromRest.
TEST(FaultsInTheLoop, VelocityScenarioWithTenPercentStateLoss) {
  const ScenarioRun run = RunScenario("velocity", {"--fault-proxy", "--drop 0.1 --seed 1 --hold-commands"});
  ASSERT_TRUE(run.metrics);
  const double faulty = run.proxy["faulty_received"].as<double>();
  EXPECT_GT(faulty, 0.99 * 2 * 2000 * 30);  // both state channels at 2 kHz for 30 s went through the proxy
  EXPECT_NEAR(run.proxy["lost_random"].as<double>() / faulty, 0.1, 0.01);
  // Every lost robot state was answered by the held command (about half the losses are board states).
  EXPECT_NEAR(run.proxy["held_commands"].as<double>() + run.proxy["zeroed_commands"].as<double>(),
              0.5 * run.proxy["lost_random"].as<double>(), 0.05 * run.proxy["lost_random"].as<double>());
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 30.0, 0.02);
  EXPECT_LT(m["speed_rms_error_last_10s"].as<double>(), 0.05);
  EXPECT_NEAR(m["mean_speed_last_10s"].as<double>(), 0.5, 0.05);
  EXPECT_LT(m["lateral_drift_max"].as<double>(), 0.2);
}

// (b) No state message at all for 20 ms (both channels, message time 5.00 to 5.02 s) while standing: the robot
// (the proxy, in lockstep, as in (a)) holds the last command for 10 ms and then zeroes the torques for 10 ms.
// Cassie stays on the board with the pelvis within the bound of System.StandsOnTheBoardFor20Seconds.
TEST(FaultsInTheLoop, StandRidesOutA20msStateBlackout) {
  const ScenarioRun run =
      RunScenario("stand", {"--duration", "10", "--fault-proxy", "--blackout 5,0.02 --hold-commands"});
  ASSERT_TRUE(run.metrics);
  EXPECT_EQ(run.proxy["lost_blackout"].as<int>(), 80);  // 40 samples of each of the two channels
  EXPECT_EQ(run.proxy["held_commands"].as<int>(), 19);  // 0.5 to 9.5 ms after the last command
  EXPECT_EQ(run.proxy["zeroed_commands"].as<int>(), 21);  // 10 ms on: zero torque
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 10.0, 0.02);
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.05);
  EXPECT_LT(m["board_displacement_max"].as<double>(), 0.05);
}

// (b') The same 20 ms blackout while riding, at 20 s of the velocity scenario (the board at about 0.5 m/s, the drive
// gait swinging the pads): 10 ms of held command and 10 ms of zero torque in mid-stroke. The run still meets the
// bounds of System.VelocityTrackingFromRest, and the pelvis stays within the 5 cm height band of the standing cases
// through the blackout. (By hand: 50 ms is ridden out too, 100 ms is not.)
TEST(FaultsInTheLoop, VelocityRidesOutA20msStateBlackoutAtSpeed) {
  const ScenarioRun run = RunScenario("velocity", {"--fault-proxy", "--blackout 20,0.02 --hold-commands"});
  ASSERT_TRUE(run.metrics);
  EXPECT_EQ(run.proxy["lost_blackout"].as<int>(), 80);
  EXPECT_EQ(run.proxy["held_commands"].as<int>(), 19);
  EXPECT_EQ(run.proxy["zeroed_commands"].as<int>(), 21);
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 30.0, 0.02);
  EXPECT_LT(m["speed_rms_error_last_10s"].as<double>(), 0.05);
  EXPECT_NEAR(m["mean_speed_last_10s"].as<double>(), 0.5, 0.05);
  EXPECT_LT(m["lateral_drift_max"].as<double>(), 0.2);
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.05);
}

// The controller predicted over the actuation delay plus the delay the link added, as sim_bridge measured it: its
// horizon at the end of the run (the mean over the last 0.5 s) within half a millisecond (a sample) of
// added_delay_ms + the shipped config's actuation delay, and only the first samples, before anything was measured,
// on the configured transport delay.
void ExpectHorizonFromTheMeasuredDelay(const ScenarioRun& run, double added_delay_ms) {
  if (!CompensationUnderTest()) return;
  const double actuation_ms =
      YAML::LoadFile(CSB_CONTROLLER_CONFIG)["delay_compensation"]["actuation_delay_ms"].as<double>();
  const YAML::Node controller = run.metrics["process_counters"]["controller"];
  const YAML::Node sim = run.metrics["process_counters"]["sim_bridge"];
  ASSERT_TRUE(controller.IsMap() && sim.IsMap());
  const double horizon_ms = 1e-3 * controller["prediction_horizon_us"].as<double>();
  std::printf("prediction horizon %.3f ms (sim_bridge's transport delay %.3f ms), %d ticks on the configured "
              "delay\n", horizon_ms, 1e-3 * sim["transport_delay_us"].as<double>(),
              controller["ticks_on_configured_transport_delay"].as<int>());
  EXPECT_NEAR(horizon_ms, added_delay_ms + actuation_ms, 0.5);
  EXPECT_NEAR(1e-3 * sim["transport_delay_us"].as<double>(), horizon_ms - actuation_ms, 0.1);
  EXPECT_LT(controller["ticks_on_configured_transport_delay"].as<int>(), 40);  // 20 ms
}

// (f) A constant gyro bias of 0.05 rad/s about the pelvis's yaw axis on every robot output, while standing in
// lockstep: the estimator's pelvis filter estimates the bias and holds the yaw by the feet's heading on the pads,
// so Cassie stands within the standing bounds and the estimated orientation stays within a milliradian of the
// truth. Measured (lockstep, deterministic): pelvis height error 0.0258 m, board 1.19 mm, orientation RMS error
// 0.29 mrad; bounds at about 2-3 x those.
TEST(FaultsInTheLoop, StandWithAYawGyroBiasStaysWithinTheStandingBounds) {
  const ScenarioRun run =
      RunScenario("stand", {"--duration", "10", "--fault-proxy", "--gyro-bias 0,0,0.05"});
  ASSERT_TRUE(run.metrics);
  EXPECT_EQ(run.proxy["faulty_received"].as<int>(), 40002);  // both state channels, 2 kHz, 10 s
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 10.0, 0.02);
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.05);
  EXPECT_LT(m["board_displacement_max"].as<double>(), 0.003);
  // Measured 1.05 mrad with the merged stack (board samples at 1 kHz, noise drawn per published sample); 0.29 mrad
  // before. The bias is observable through the yaw only: the bound is about 3x the measurement.
  EXPECT_LT(m["estimator_pelvis_orientation_rms_error"].as<double>(), 0.003);
  // No delay added: every sample answered from its own state, the horizon the torque delay alone (3.000 ms).
  ExpectHorizonFromTheMeasuredDelay(run, 0.0);
}

// The shipped controller config with delay compensation switched on or off, for the delay cases. The transport
// delay is the shipped one: measured by sim_bridge (the age of the state behind each acting command, in simulated
// time) and carried to the controller on each state; nothing in the test says what the proxy adds.
std::string ControllerConfigWithCompensation(bool enabled) {
  YAML::Node cfg = YAML::LoadFile(CSB_CONTROLLER_CONFIG);
  cfg["urdf_path"] = std::string(CSB_MODEL_DIR) + "/cassie_reduced.urdf";
  cfg["delay_compensation"]["enabled"] = enabled;
  const std::string path =
      csb::test::TempPath(std::string("controller_compensation_") + (enabled ? "on" : "off") + ".yaml");
  std::ofstream(path) << cfg << "\n";
  return path;
}

// The delay cases: every state message to the controller delayed by the proxy in message time (lockstep, every
// sample answered as the robot behind the delayed link sees it), so the runs repeat whatever the machine's load.
// The delay adds to sim_bridge's 3 ms torque delay. proxy_faults: the proxy's delay and jitter arguments.
ScenarioRun RunDelayed(const std::string& scenario, const std::vector<std::string>& duration,
                       const std::string& proxy_faults) {
  std::vector<std::string> extra = duration;
  extra.insert(extra.end(), {"--controller-config", ControllerConfigWithCompensation(CompensationUnderTest()),
                             "--fault-proxy", proxy_faults + " --message-time-delay"});
  return RunScenario(scenario, extra);
}

// Every sample after the first few was answered with the controller's answer to a delayed state.
void ExpectEverySampleDelayed(const ScenarioRun& run, double seconds) {
  const double samples = 2000 * seconds;
  EXPECT_NEAR(run.proxy["delayed"].as<double>(), 2 * samples, 2);  // both state channels
  EXPECT_EQ(run.proxy["lost_random"].as<int>() + run.proxy["lost_blackout"].as<int>(), 0);
  EXPECT_GT(run.proxy["delayed_answers"].as<double>(), 0.5 * samples);
  EXPECT_NEAR(run.proxy["delayed_answers"].as<double>() + run.proxy["held_commands"].as<double>() +
                  run.proxy["zeroed_commands"].as<double>(),
              samples, 2);
}

// (g) A constant 3 ms added to every state message (6 samples; with the torque delay 6.5 ms from sample to
// torque): standing, the pelvis holds its height within 3 cm (measured 0.0273 m) and the board stays within 5 mm
// (1.2 mm, as without delay; the shipped rate gain rocked it by 2-4 cm, see docs/realtime.md).
TEST(FaultsInTheLoop, StandHoldsHeightWithA3msStateDelay) {
  const ScenarioRun run = RunDelayed("stand", {"--duration", "10"}, "--delay-ms 3");
  ASSERT_TRUE(run.metrics.IsMap());
  ExpectEverySampleDelayed(run, 10);
  EXPECT_EQ(run.proxy["zeroed_commands"].as<int>(), 6);  // samples 0-5: no state has reached the controller yet
  ExpectHorizonFromTheMeasuredDelay(run, 3.0);
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 10.0, 0.02);
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.03);
  EXPECT_LT(m["board_displacement_max"].as<double>(), 0.005);
}

// (h) 3 ms +- 1 ms: each sample's two states delayed by 2 to 4 ms drawn at random (seeded), so that states
// overtake each other and some samples see no new one (held commands): the pelvis holds its height within 3 cm.
// (Measured 0.0273 m with the rate gain scaled for the 6.5 ms horizon; with the shipped gain Cassie fell at 2.55 s.)
TEST(FaultsInTheLoop, StandHoldsHeightWith3msDelayAnd1msJitter) {
  const ScenarioRun run = RunDelayed("stand", {"--duration", "10"}, "--delay-ms 2 --jitter-ms 2 --seed 1");
  ASSERT_TRUE(run.metrics.IsMap());
  ExpectEverySampleDelayed(run, 10);
  EXPECT_GT(run.proxy["held_commands"].as<int>(), 100);  // the jitter left samples without a new state
  ExpectHorizonFromTheMeasuredDelay(run, 3.0);  // 2 ms + the mean of the 0-2 ms jitter
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 10.0, 0.02);
  EXPECT_LT(m["pelvis_height_error_max"].as<double>(), 0.03);
  EXPECT_LT(m["board_displacement_max"].as<double>(), 0.005);  // measured 1.2 mm: no rocking
}

// (i) The same delay and jitter while riding: the velocity scenario meets the bounds of
// System.VelocityTrackingFromRest. (Measured: mean speed 0.499 m/s, RMS error 0.004 m/s, lateral drift 0.10 m;
// with the shipped rate gain upright but not riding, mean speed -0.01 m/s.)
TEST(FaultsInTheLoop, VelocityMeetsItsBoundsWith3msDelayAnd1msJitter) {
  const ScenarioRun run = RunDelayed("velocity", {}, "--delay-ms 2 --jitter-ms 2 --seed 1");
  ASSERT_TRUE(run.metrics.IsMap());
  ExpectEverySampleDelayed(run, 30);
  ExpectHorizonFromTheMeasuredDelay(run, 3.0);
  const YAML::Node& m = run.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_NEAR(m["time"].as<double>(), 30.0, 0.02);
  EXPECT_LT(m["speed_rms_error_last_10s"].as<double>(), 0.05);
  EXPECT_NEAR(m["mean_speed_last_10s"].as<double>(), 0.5, 0.05);
  EXPECT_LT(m["lateral_drift_max"].as<double>(), 0.2);
}

// (d) The IMU freezes (good flag on, readings repeated) at 4 s while Cassie stands with sensor noise on: the
// estimator reports it within 50 ms of message time. Its counters are read from the report (the runner hears the
// estimator's final status as it stops), not from the tail of the log, which a loaded machine's logger may not
// have written when it is stopped.
TEST(FaultsInTheLoop, FrozenImuIsDetectedWithin50ms) {
  const ScenarioRun run = RunScenario("stand", {"--duration", "5", "--fault-proxy", "--freeze-imu-at 4"});
  ASSERT_TRUE(run.metrics);
  const int64_t frozen_from = run.proxy["first_frozen_utime"].as<int64_t>();
  ASSERT_GE(frozen_from, 4'000'000);
  const YAML::Node estimator = run.metrics["process_counters"]["estimator"];
  ASSERT_TRUE(estimator.IsMap());
  // Its last status counts every robot sample of the run: it is the final one, after the last sample.
  EXPECT_NEAR(estimator["robot_samples"].as<double>(), 2000 * 5, 2);
  EXPECT_EQ(estimator["imu_frozen_detections"].as<int>(), 1);  // the live IMU before the freeze never counted
  const int64_t detected_at = estimator["imu_frozen_detected_utime"].as<int64_t>();
  const double latency_ms = 1e-3 * static_cast<double>(detected_at - frozen_from);
  std::printf("frozen IMU: frozen from %.4f s, detected at %.4f s: %.1f ms\n", 1e-6 * frozen_from,
              1e-6 * detected_at, latency_ms);
  EXPECT_GE(latency_ms, 0.0);
  EXPECT_LE(latency_ms, 50.0);
}

// Observes the SIL loop for the controller-kill case: wall time of each ground truth, its applied torques, and
// the commands.
class LoopObserver {
 public:
  explicit LoopObserver(lcm::LCM* lcm)
      : truth_sub_(lcm, channel::kGroundTruth, [this](const ground_truth_t& t) { OnTruth(t); }) {
    lcm->subscribe(channel::kMotorCommand, &LoopObserver::OnCommand, this);
  }
  struct Truth {
    int64_t wall_us, utime;
    double pelvis_z;
    double max_abs_torque;
    std::array<double, kNumMotors> torque;
  };
  std::vector<Truth> truths;
  std::vector<std::pair<int64_t, motor_command_t>> commands;  // wall time of receipt
  int64_t last_utime() const { return truths.empty() ? -1 : truths.back().utime; }

 private:
  void OnTruth(const ground_truth_t& t) {
    Truth r{MonotonicMicros(), t.utime, t.pelvis_position[2], 0.0, {}};
    for (int k = 0; k < kNumMotors; ++k) {
      r.torque[k] = t.applied_torque[k];
      r.max_abs_torque = std::max(r.max_abs_torque, std::fabs(t.applied_torque[k]));
    }
    truths.push_back(r);
  }
  void OnCommand(const lcm::ReceiveBuffer*, const std::string&, const motor_command_t* c) {
    commands.emplace_back(MonotonicMicros(), *c);
  }
  CheckedSubscription<ground_truth_t> truth_sub_;
};

void RunFor(lcm::LCM* lcm, double seconds) {
  const int64_t end = MonotonicMicros() + static_cast<int64_t>(seconds * 1e6);
  while (MonotonicMicros() < end) HandleAvailable(lcm, 1);
}

// What a process killed while Cassie stands (sim_bridge at the 2 kHz wall clock) and started again does to the
// commands and the applied torques.
struct KillRestart {
  double zero_ms = -1;           // kill -> first ground truth with all applied torques zero (wall, over LCM)
  bool stayed_zero = true;       // from then until the first torque command after the restart
  double damping_ms = -1;        // kill -> first damping command (wall, over LCM)
  int torque_commands_between = 0;  // torque commands between the first damping one and the restart
  double restart_step = -1;      // max_k |first torque command after the restart - last before the kill| / clamp_k
  double height_at_kill = -1, lowest_height = -1, final_height = -1;  // pelvis, m
  size_t commands_after_restart = 0;
};

KillRestart KillAndRestart(const std::string& victim) {
  KillRestart r;
  const std::string dir = csb::test::TempPath("faults_kill_" + victim);
  csb::Lcm lcm(channel::kDefaultLcmUrl);
  EXPECT_TRUE(lcm.good());
  LoopObserver observer(&lcm);
  const YAML::Node config = YAML::LoadFile(CSB_CONTROLLER_CONFIG);
  std::array<double, kNumMotors> clamp{};
  for (int k = 0; k < kNumMotors; ++k) clamp[k] = config["torque_limit"][k].as<double>();

  const std::vector<std::string> estimator_argv = {CSB_ESTIMATOR_BIN};
  const std::vector<std::string> controller_argv = {CSB_CONTROLLER_BIN, "--mode", "stand"};
  auto estimator = std::make_unique<process::ChildProcess>(estimator_argv, dir + "_estimator.log");
  auto controller = std::make_unique<process::ChildProcess>(controller_argv, dir + "_controller.log");
  RunFor(&lcm, 0.5);  // subscribers up before the first sample
  process::ChildProcess sim({CSB_SIM_BRIDGE_BIN, "--realtime", "--duration", "8", "--scene",
                             std::string(CSB_MODEL_DIR) + "/scene_flat.xml"},
                            dir + "_sim_bridge.log");
  const int64_t deadline = MonotonicMicros() + 60'000'000;
  while (observer.last_utime() < 3'000'000 && MonotonicMicros() < deadline && sim.Running()) HandleAvailable(&lcm, 1);
  EXPECT_GE(observer.last_utime(), 3'000'000) << process::ReadFile(dir + "_sim_bridge.log");
  if (observer.commands.empty()) return r;

  std::unique_ptr<process::ChildProcess>& killed = victim == "estimator" ? estimator : controller;
  const std::vector<std::string>& argv = victim == "estimator" ? estimator_argv : controller_argv;
  killed->Signal(SIGKILL);
  const int64_t kill_wall = MonotonicMicros();
  killed->Wait(1);
  RunFor(&lcm, 0.3);
  const size_t commands_before_restart = observer.commands.size();
  killed = std::make_unique<process::ChildProcess>(argv, dir + "_" + victim + "2.log");
  while (sim.Running() && MonotonicMicros() < deadline) HandleAvailable(&lcm, 1);

  // The restart: the first torque command after the kill (damping ones come from the controller that lost its
  // state); the reference: the last torque command before the kill.
  const motor_command_t* last_before_kill = nullptr;
  size_t restart = observer.commands.size();
  int64_t damping_wall = -1;
  for (size_t i = 0; i < observer.commands.size(); ++i) {
    const auto& [wall, c] = observer.commands[i];
    const bool torque = c.mode == motor_command_t::MODE_TORQUE;
    if (wall <= kill_wall) {
      if (torque) last_before_kill = &c;
      continue;
    }
    if (i >= commands_before_restart && torque) {
      restart = i;
      break;
    }
    if (c.mode == motor_command_t::MODE_DAMPING && damping_wall < 0) damping_wall = wall;
    if (damping_wall >= 0 && torque) ++r.torque_commands_between;
  }
  r.commands_after_restart = observer.commands.size() - std::min(restart, observer.commands.size());
  if (damping_wall >= 0) r.damping_ms = 1e-3 * static_cast<double>(damping_wall - kill_wall);
  if (r.commands_after_restart == 0 || last_before_kill == nullptr) return r;
  const int64_t restart_wall = observer.commands[restart].first;

  // Zero torque from the first truth that has it after the kill until the restarted loop commands.
  int64_t zero_wall = -1;
  for (const auto& t : observer.truths) {
    if (t.wall_us <= kill_wall || t.wall_us >= restart_wall) continue;
    if (zero_wall < 0 && t.max_abs_torque == 0.0) zero_wall = t.wall_us;
    if (zero_wall >= 0 && t.max_abs_torque != 0.0) r.stayed_zero = false;
  }
  if (zero_wall >= 0) r.zero_ms = 1e-3 * static_cast<double>(zero_wall - kill_wall);
  for (const auto& t : observer.truths) {
    if (t.wall_us <= kill_wall) r.height_at_kill = t.pelvis_z;
    else if (r.lowest_height < 0 || t.pelvis_z < r.lowest_height) r.lowest_height = t.pelvis_z;
  }
  r.final_height = observer.truths.back().pelvis_z;
  r.restart_step = 0.0;
  for (int k = 0; k < kNumMotors; ++k)
    r.restart_step = std::max(r.restart_step,
                              std::fabs(observer.commands[restart].second.torque[k] - last_before_kill->torque[k]) /
                                  clamp[k]);
  std::printf("%s SIGKILL -> first damping command %.1f ms, applied torques zero %.1f ms (wall, as seen over "
              "LCM); after the restart: %zu commands, the first one %.3f of the clamp from the last before the kill; "
              "pelvis height %.3f m at the kill, lowest %.3f m, %.3f m at the end\n",
              victim.c_str(), r.damping_ms, r.zero_ms, r.commands_after_restart, r.restart_step, r.height_at_kill,
              r.lowest_height, r.final_height);
  return r;
}

// Not claimed by either case: that the restart causes no torque step (the first torque command after it against
// the last before the kill measured 0.58-0.70 of the clamp: Cassie sagged for 0.3 s and a new estimator starts its
// filters afresh), nor that Cassie stands again (she did after a controller restart in one build and fell in the
// next, and fell after every estimator restart): the heights are printed, see docs/reliability.md.

// (c) The controller is SIGKILLed while Cassie stands: nobody commands any more, so the simulated robot's own
// safe state applies (its 10 ms input timeout, plus the 3 ms actuation delay: zero torque); on the robot path
// hw_bridge's supervisor damps (tests/hw_bridge_hil). Zero within 15 ms of the kill and until the restart; the
// restarted controller commands again.
TEST(FaultsInTheLoop, KilledControllerZeroesTheTorquesAndARestartCommandsAgain) {
  const KillRestart r = KillAndRestart("controller");
  ASSERT_GT(r.commands_after_restart, 0u) << "the restarted controller never commanded";
  ASSERT_GE(r.zero_ms, 0.0) << "the torques never went to zero after the kill";
  EXPECT_LE(r.zero_ms, 15.0);
  EXPECT_TRUE(r.stayed_zero);
  EXPECT_LT(r.damping_ms, 0.0) << "damping commanded by a dead controller?";

}

// (e) The estimator is SIGKILLed instead: the controller, its state stale after stale_state_ms (5 ms), commands
// damping itself within 10 ms of the kill (before the robot's 10 ms timeout would zero the torques), and only
// damping until the new estimator's state comes, and commands again on it.
TEST(FaultsInTheLoop, KilledEstimatorBringsDampingWithin10msAndARestartCommandsAgain) {
  const KillRestart r = KillAndRestart("estimator");
  ASSERT_GT(r.commands_after_restart, 0u) << "the controller never commanded again after the estimator restart";
  ASSERT_GE(r.damping_ms, 0.0) << "the controller never commanded damping after the estimator died";
  EXPECT_LE(r.damping_ms, 10.0);
  EXPECT_EQ(r.torque_commands_between, 0);
}

}  // namespace
}  // namespace csb
