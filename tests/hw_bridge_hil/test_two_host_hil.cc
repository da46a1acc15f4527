// Hardware-in-the-loop test over the robot's real network layout: robot_emulator (the MuJoCo scene behind Cassie's
// UDP protocol and the board's CAN frames) alone in a "robot" namespace at 10.10.10.3, hw_bridge + estimator +
// controller --mode stand in a "user PC" namespace at 10.10.10.100, LCM on the PC's loopback (ttl=0), the two
// joined by a veth pair. Cassie must stand on the board for 20 s; then the controller is SIGKILLed and the robot
// must be in damping within 15 ms; then hw_bridge is killed and the robot must zero its own inputs after 10 ms.
// A second case rides: the operator process reads the emulated radio (mode switch to ride, full speed stick with
// the knob at 0.5 m/s) and the same controller binary rides for 30 s from rest, then the switch goes to stand.
// Needs root (network namespaces); skipped with a message otherwise.
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/cassie_joints.h>
#include <csb/channels.h>
#include <csb/monotonic_clock.h>
#include <csb/process/child_process.h>

#include "hil_network.h"
#include "status_listener.h"
#include "trace_csv.h"

namespace csb::hil {
namespace {

constexpr const char* kLcmUrl = csb::channel::kDefaultLcmUrl;
constexpr double kBalanceSeconds = 20.0;
constexpr double kDampingMarginNm = 1.0;      // tau within this of -gain * speed (a recent speed): damping
constexpr int kDampingSpeedWindowRows = 12;   // speeds of the last 6 ms: the torque was computed from one of them
constexpr double kStanceTorqueNm = 10.0;      // some motor above this just before the kill: it was standing

std::array<double, kNumMotors> SupervisorDamping() {
  const YAML::Node damping = YAML::LoadFile(HW_BRIDGE_CONFIG)["damping"];
  const std::array<const char*, kMotorsPerLeg> keys = {"hip_roll", "hip_yaw", "hip_pitch", "knee", "toe"};
  std::array<double, kNumMotors> gains{};
  for (int m = 0; m < kNumMotors; ++m) gains[m] = damping[keys[m % kMotorsPerLeg]].as<double>();
  return gains;
}

// Column indices of the trace.
struct TraceColumns {
  int time = -1, state = -1, received = -1, held = -1, pelvis_z = -1, board_x = -1, board_y = -1;
  std::array<int, kNumMotors> input{}, applied{}, velocity{};

  explicit TraceColumns(const TraceTable& t)
      : time(t.Column("time_us")), state(t.Column("input_state")), received(t.Column("received")),
        held(t.Column("held")),
        pelvis_z(t.Column("pelvis_z")), board_x(t.Column("board_x")), board_y(t.Column("board_y")) {
    for (int m = 0; m < kNumMotors; ++m) {
      const std::string name(kMotorNames[m]);
      input[m] = t.Column("input_" + name);
      applied[m] = t.Column("applied_" + name);
      velocity[m] = t.Column("velocity_" + name);
    }
  }
  bool complete() const {
    bool ok = time >= 0 && state >= 0 && received >= 0 && held >= 0 && pelvis_z >= 0 && board_x >= 0 && board_y >= 0;
    for (int m = 0; m < kNumMotors; ++m) ok = ok && input[m] >= 0 && applied[m] >= 0 && velocity[m] >= 0;
    return ok;
  }
};

class TraceAnalysis {
 public:
  TraceAnalysis(const TraceTable& table, const std::array<double, kNumMotors>& damping)
      : t_(table), c_(table), damping_(damping) {}

  bool complete() const { return c_.complete(); }
  int64_t Time(size_t i) const { return static_cast<int64_t>(t_.rows[i][c_.time]); }
  double Value(size_t i, int column) const { return t_.rows[i][column]; }
  size_t size() const { return t_.rows.size(); }
  const TraceColumns& columns() const { return c_; }

  // First row at or after time_us (size() when none).
  size_t RowAt(int64_t time_us) const {
    size_t i = 0;
    while (i < size() && Time(i) < time_us) ++i;
    return i;
  }

  // Every motor's torque (of the given columns) explained by damping of its recent speed.
  bool DampingLike(size_t i, const std::array<int, kNumMotors>& torque) const {
    return DampingExplains(i, [&](int m) { return Value(i, torque[m]); });
  }

  // Whether torque_of(m) is -d w for one of the motor's speeds w of the last 6 ms (the supervisor damped one of
  // them; the trace has the true speeds, it the measured ones), within the margin: bounded on both sides, so that
  // zero torque on a moving joint, or a push the wrong way, is not damping.
  template <typename TorqueOf>
  bool DampingExplains(size_t i, TorqueOf torque_of) const {
    const size_t first = i >= kDampingSpeedWindowRows ? i - kDampingSpeedWindowRows : 0;
    for (int m = 0; m < kNumMotors; ++m) {
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (size_t k = first; k <= i; ++k) {
        const double damping_torque = -damping_[m] * Value(k, c_.velocity[m]);
        low = std::min(low, damping_torque);
        high = std::max(high, damping_torque);
      }
      const double tau = torque_of(m);
      if (tau < low - kDampingMarginNm || tau > high + kDampingMarginNm) return false;
    }
    return true;
  }

  bool Zero(size_t i, const std::array<int, kNumMotors>& torque) const {
    for (int m = 0; m < kNumMotors; ++m) {
      if (std::fabs(Value(i, torque[m])) > 1e-3) return false;
    }
    return true;
  }

  // Time from which `holds` is true on every row up to end_us; -1 when it never settles.
  template <typename Predicate>
  int64_t SettledSince(int64_t from_us, int64_t end_us, Predicate holds) const {
    int64_t since = -1;
    for (size_t i = RowAt(from_us); i < size() && Time(i) < end_us; ++i) {
      if (!holds(i)) {
        since = -1;
      } else if (since < 0) {
        since = Time(i);
      }
    }
    return since;
  }

  double MaxAbsTorque(size_t i, const std::array<int, kNumMotors>& torque) const {
    double m = 0;
    for (int k = 0; k < kNumMotors; ++k) m = std::max(m, std::fabs(Value(i, torque[k])));
    return m;
  }

 private:
  const TraceTable& t_;
  TraceColumns c_;
  std::array<double, kNumMotors> damping_;
};

bool SleepWhileAlive(double seconds, const std::vector<process::ChildProcess*>& children) {
  const int64_t end = MonotonicMicros() + static_cast<int64_t>(seconds * 1e6);
  while (MonotonicMicros() < end) {
    for (process::ChildProcess* child : children) {
      if (!child->Running()) return false;
    }
    usleep(20000);
  }
  return true;
}

bool RealTimePriorityAvailable() { return RunToCompletion({CHRT_BINARY, "-f", "20", "/bin/true"}, "", 10) == 0; }

class TwoHostHil : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to create network namespaces (ip netns add); not run";
    DeleteStaleNamespaces(IP_BINARY);
    network_ = std::make_unique<HilNetwork>(IP_BINARY);
    if (!network_->ok()) GTEST_SKIP() << "network namespaces or veth not available here: " << network_->error();
    dir_ = "/tmp/" + network_->robot_namespace();
    ASSERT_EQ(RunToCompletion({"/bin/mkdir", "-p", dir_}, "", 10), 0);
    // SCHED_FIFO as on the robot's computers: without it a loaded build machine delays the 2 kHz loops by ms. The
    // emulator stands for a computer of its own, so it goes first; hw_bridge, the link's keeper, next.
    realtime_ = RealTimePriorityAvailable();
  }

  void TearDown() override {
    if (network_ && !dir_.empty()) RunToCompletion({"/bin/rm", "-rf", dir_}, "", 10);
  }

  std::vector<std::string> Rt(int priority, const std::vector<std::string>& argv) const {
    std::vector<std::string> full;
    if (realtime_) full = {CHRT_BINARY, "-f", std::to_string(priority)};
    full.insert(full.end(), argv.begin(), argv.end());
    return full;
  }

  std::string Logs() const {
    std::string s;
    for (const char* name : {"robot_emulator", "hw_bridge", "estimator", "controller", "operator"}) {
      s += std::string("---- ") + name + ".log\n" + process::ReadFile(dir_ + "/" + name + ".log");
    }
    return s;
  }

  std::unique_ptr<HilNetwork> network_;
  std::string dir_;
  bool realtime_ = false;
};

TEST_F(TwoHostHil, StandsOnTheBoardThenDampsWhenTheControllerDies) {
  const std::string board_socket = dir_ + "/board.sock";
  const std::string summary_path = dir_ + "/summary.json", trace_path = dir_ + "/trace.csv";
  std::printf("HIL: namespaces %s, %s; real-time priority %s\n", network_->robot_namespace().c_str(),
              network_->pc_namespace().c_str(), realtime_ ? "SCHED_FIFO" : "unavailable");

  // Declared after the network: destroyed (SIGKILL and reaped) before the namespaces are deleted.
  process::ChildProcess emulator(
      network_->InRobot(Rt(30, {ROBOT_EMULATOR, "--board-socket", board_socket, "--hold", "-1", "--summary",
                            summary_path, "--trace", trace_path, "--trace-max-s", "60"})),
      dir_ + "/robot_emulator.log");
  for (int i = 0; i < 200 && access(board_socket.c_str(), F_OK) != 0 && emulator.Running(); ++i) usleep(50000);
  ASSERT_EQ(access(board_socket.c_str(), F_OK), 0) << "robot_emulator did not start\n" << Logs();

  process::ChildProcess bridge(network_->InPc(Rt(25, {HW_BRIDGE, "--can-socket", board_socket, "--lcm-url", kLcmUrl})),
                               dir_ + "/hw_bridge.log");
  process::ChildProcess estimator(network_->InPc(Rt(20, {ESTIMATOR, "--lcm-url", kLcmUrl})), dir_ + "/estimator.log");
  process::ChildProcess controller(
      network_->InPc(Rt(20, {CONTROLLER, "--mode", "stand", "--config", CONTROLLER_CONFIG, "--lcm-url", kLcmUrl})),
      dir_ + "/controller.log");
  StatusListener bridge_status(network_->pc_namespace(), kLcmUrl, "STATUS_hw_bridge");
  const std::vector<process::ChildProcess*> all = {&emulator, &bridge, &estimator, &controller};

  // On the gantry until the controller's commands go through hw_bridge, then one more second for the estimator.
  bool commanding = false;
  for (int i = 0; i < 600 && !commanding; ++i) {
    ASSERT_TRUE(SleepWhileAlive(0.05, all)) << "a process exited during start-up\n" << Logs();
    const auto status = bridge_status.Latest();
    commanding = status && status->detail.rfind("supervisor command", 0) == 0;
  }
  ASSERT_TRUE(commanding) << "hw_bridge never forwarded controller commands: " << bridge_status.error() << "\n"
                          << Logs();
  ASSERT_TRUE(SleepWhileAlive(1.0, all)) << Logs();
  emulator.Signal(SIGUSR2);  // lowered from the gantry
  ASSERT_TRUE(SleepWhileAlive(kBalanceSeconds + 0.1, all)) << "a process exited while standing\n" << Logs();

  const int64_t controller_kill_us = MonotonicMicros();
  controller.Signal(SIGKILL);
  usleep(300000);
  const int64_t bridge_timeouts = bridge_status.Counter("entered_command_timeout");
  const int64_t bridge_received = bridge_status.Counter("seq_received");
  const int64_t bridge_lost = bridge_status.Counter("seq_lost");
  const int64_t bridge_wrong_size = bridge_status.Counter("udp_wrong_size");
  const int64_t bridge_board = bridge_status.Counter("board_samples");
  const int64_t bridge_can_errors = bridge_status.Counter("can_bad_checksum") +
                                    bridge_status.Counter("can_incomplete_sets") +
                                    bridge_status.Counter("can_short_reads");
  const int64_t bridge_late = bridge_status.Counter("late_periods");
  const int64_t bridge_late_answers = bridge_status.Counter("late_answers");
  const int64_t bridge_kill_us = MonotonicMicros();
  bridge.Signal(SIGKILL);
  usleep(200000);
  emulator.Signal(SIGTERM);
  ASSERT_EQ(emulator.Wait(20), 0) << Logs();
  estimator.Signal(SIGTERM);

  // ---- what the robot saw
  const YAML::Node summary = YAML::LoadFile(summary_path);
  TraceTable table;
  std::string error;
  ASSERT_TRUE(ReadTraceCsv(trace_path, &table, &error)) << error;
  const TraceAnalysis trace(table, SupervisorDamping());
  ASSERT_TRUE(trace.complete()) << "trace columns missing";
  const TraceColumns& c = trace.columns();

  // Balance: pelvis height over the 20 s after the release, against its height at the release.
  const int64_t release_us = summary["release_us"].as<int64_t>();
  ASSERT_GT(release_us, 0);
  ASSERT_GE(controller_kill_us - release_us, static_cast<int64_t>(kBalanceSeconds * 1e6));
  const size_t release_row = trace.RowAt(release_us);
  ASSERT_LT(release_row, trace.size());
  const double z0 = trace.Value(release_row, c.pelvis_z);
  double height_error = 0, board_drift = 0;
  size_t not_commanded = 0, cycles_with_command = 0, robot_timeouts = 0;
  const size_t kill_row = trace.RowAt(controller_kill_us);
  for (size_t i = release_row; i < kill_row; ++i) {
    height_error = std::max(height_error, std::fabs(trace.Value(i, c.pelvis_z) - z0));
    board_drift = std::max(board_drift, std::hypot(trace.Value(i, c.board_x) - trace.Value(release_row, c.board_x),
                                                   trace.Value(i, c.board_y) - trace.Value(release_row, c.board_y)));
    if (trace.Value(i, c.state) != 1) ++not_commanded;  // 1: InputState::kCommand
    if (i > release_row && trace.Value(i, c.state) == 2 && trace.Value(i - 1, c.state) != 2) ++robot_timeouts;
    if (trace.Value(i, c.received) != 0) ++cycles_with_command;
  }
  ASSERT_GT(kill_row, 0u);
  const double stance_torque = trace.MaxAbsTorque(kill_row - 1, c.applied);

  // Controller killed: hw_bridge's supervisor must put the robot's torques in damping.
  const int64_t input_damping_us = trace.SettledSince(controller_kill_us, bridge_kill_us,
                                                      [&](size_t i) { return trace.DampingLike(i, c.input); });
  const int64_t applied_damping_us = trace.SettledSince(controller_kill_us, bridge_kill_us,
                                                        [&](size_t i) { return trace.DampingLike(i, c.applied); });
  // The same rule on zero torque (a bridge that cut the drives instead of damping them): on this run's speeds it
  // must not pass, or the check above could not tell damping from nothing.
  const int64_t zero_as_damping_us = trace.SettledSince(
      controller_kill_us, bridge_kill_us, [&](size_t i) { return trace.DampingExplains(i, [](int) { return 0.0; }); });
  // hw_bridge killed: the robot's own 10 ms input timeout must zero the drives.
  int64_t robot_timeout_us = -1;
  for (const YAML::Node& t : summary["input_transitions"]) {
    if (t["state"].as<std::string>() == "timeout" && t["time_us"].as<int64_t>() > bridge_kill_us) {
      robot_timeout_us = t["time_us"].as<int64_t>();
      break;
    }
  }
  const int64_t end_us = trace.Time(trace.size() - 1) + 1;
  const int64_t applied_zero_us =
      trace.SettledSince(bridge_kill_us, end_us, [&](size_t i) { return trace.Zero(i, c.applied); });

  const double emu_received = summary["sequence"]["received"].as<double>();
  const double emu_lost = summary["sequence"]["lost"].as<double>();
  const double command_cycle_ratio =
      static_cast<double>(cycles_with_command) / static_cast<double>(std::max<size_t>(kill_row - release_row, 1));
  std::printf("HIL balance: %.1f s after release, pelvis z0 %.4f m, max |z - z0| %.4f m, board drift %.4f m, "
              "robot timeouts %zu (%zu cycles), stance max |tau| %.1f N m\n",
              (controller_kill_us - release_us) * 1e-6, z0, height_error, board_drift, robot_timeouts, not_commanded,
              stance_torque);
  std::printf("HIL controller SIGKILL -> robot input damping %.2f ms, applied torque damping %.2f ms "
              "(hw_bridge entered_command_timeout %lld); zero torque would pass as damping from %.2f ms\n",
              input_damping_us < 0 ? -1.0 : (input_damping_us - controller_kill_us) * 1e-3,
              applied_damping_us < 0 ? -1.0 : (applied_damping_us - controller_kill_us) * 1e-3,
              static_cast<long long>(bridge_timeouts),
              zero_as_damping_us < 0 ? -1.0 : (zero_as_damping_us - controller_kill_us) * 1e-3);
  std::printf("HIL hw_bridge SIGKILL -> robot input timeout %.2f ms, applied torque zero %.2f ms\n",
              robot_timeout_us < 0 ? -1.0 : (robot_timeout_us - bridge_kill_us) * 1e-3,
              applied_zero_us < 0 ? -1.0 : (applied_zero_us - bridge_kill_us) * 1e-3);
  std::printf("HIL packets: robot took a command in %.2f %% of its cycles while standing, %.0f in all, header "
              "skipped %.0f, superseded %s, wrong size %s, foreign %s, late cycles %s (max %s us); hw_bridge received "
              "%lld, lost %lld, wrong size %lld, late periods %lld, late answers %lld, board samples %lld, "
              "CAN errors %lld\n",
              100.0 * command_cycle_ratio, emu_received, emu_lost,
              summary["udp"]["superseded"].as<std::string>().c_str(),
              summary["udp"]["wrong_size"].as<std::string>().c_str(),
              summary["udp"]["foreign_sender"].as<std::string>().c_str(),
              summary["late_cycles"].as<std::string>().c_str(), summary["max_late_us"].as<std::string>().c_str(),
              static_cast<long long>(bridge_received), static_cast<long long>(bridge_lost),
              static_cast<long long>(bridge_wrong_size), static_cast<long long>(bridge_late),
              static_cast<long long>(bridge_late_answers),
              static_cast<long long>(bridge_board), static_cast<long long>(bridge_can_errors));
  RecordProperty("pelvis_height_error_max_mm", static_cast<int>(std::lround(height_error * 1000)));
  RecordProperty("damping_after_kill_us", static_cast<int>(applied_damping_us - controller_kill_us));

  EXPECT_LT(height_error, 0.05) << "pelvis height left the 5 cm band";
  // A shared build machine can hold the user PC's processes (or the kernel's packet processing) off the CPU for more
  // than the 10 ms the robot waits; a rare lapse is tolerated, a habit is not.
  EXPECT_LE(robot_timeouts, 2u) << "the robot's own input timeout fired while the stack was up";
  EXPECT_GT(stance_torque, kStanceTorqueNm) << "not standing on its motors before the kill: nothing to measure";
  ASSERT_GE(applied_damping_us, 0) << "torques never settled in damping after the controller died";
  EXPECT_LE(applied_damping_us - controller_kill_us, 15000);
  EXPECT_TRUE(zero_as_damping_us < 0 || zero_as_damping_us - controller_kill_us > 15000)
      << "zero torque passes the damping rule on this run: the rule does not tell damping from nothing";
  EXPECT_GE(bridge_timeouts, 1);
  ASSERT_GE(robot_timeout_us, 0) << "the robot never timed out after hw_bridge died";
  EXPECT_NEAR((robot_timeout_us - bridge_kill_us) * 1e-3, 10.5, 1.5);  // 10 ms after the last packet, +1 cycle
  ASSERT_GE(applied_zero_us, 0);
  EXPECT_LE(applied_zero_us - bridge_kill_us, 15000);
  // The robot's header skips are not losses: hw_bridge can send twice in one robot cycle and the robot keeps the
  // newest. Loss shows as robot cycles without a command, and as hw_bridge's own header count.
  EXPECT_GT(command_cycle_ratio, 0.9);
  EXPECT_EQ(summary["udp"]["wrong_size"].as<int>(), 0);
  EXPECT_EQ(summary["udp"]["foreign_sender"].as<int>(), 0);
  EXPECT_GT(bridge_received, 0);
  EXPECT_LT(static_cast<double>(bridge_lost) / bridge_received, 0.01);
  EXPECT_EQ(bridge_wrong_size, 0);
  EXPECT_GT(bridge_board, 0);
  EXPECT_EQ(bridge_can_errors, 0);
  if (HasFailure()) std::fputs(Logs().c_str(), stdout);
}

// The SIL velocity test's bounds (tests/system/test_scenarios.cc, VelocityTrackingFromRest) and its radio.
// After the switch to stand the board, rolling at 0.5 m/s, is braked to rest first (controller.yaml's
// stand_brake_speed rule); the SIL stop from 0.5 m/s is at rest (< 0.05 m/s) 6.0 s after the command (docs/controller.md).
constexpr double kRideSeconds = 30.0, kStandAfterRideSeconds = 9.0;
constexpr double kRestSpeed = 0.05, kRestWithinSeconds = 8.0;
constexpr double kRideSpeed = 0.5;
// Knob at -0.25: 0.2 + 0.375 * (1.0 - 0.2) = 0.5 m/s speed limit (tools/operator/config/operator.yaml), full stick.
constexpr char kRideRadio[] = "0:6=1,0=1,4=-0.25";
constexpr char kStandRadio[] = "30:6=0";
constexpr double kFallDrop = 0.3;  // pelvis this far below its release height: fallen (the scenario metrics' rule)

TEST_F(TwoHostHil, RidesAtHalfAMetrePerSecondOverTheRobotsProtocolThenStandsOnTheRadioSwitch) {
  const std::string board_socket = dir_ + "/board.sock";
  const std::string summary_path = dir_ + "/summary.json", trace_path = dir_ + "/trace.csv";
  std::printf("HIL ride: namespaces %s, %s; real-time priority %s\n", network_->robot_namespace().c_str(),
              network_->pc_namespace().c_str(), realtime_ ? "SCHED_FIFO" : "unavailable");
  process::ChildProcess emulator(
      network_->InRobot(Rt(30, {ROBOT_EMULATOR, "--board-socket", board_socket, "--hold", "-1", "--radio", kRideRadio,
                                "--radio", kStandRadio, "--summary", summary_path, "--trace", trace_path,
                                "--trace-max-s", "80"})),
      dir_ + "/robot_emulator.log");
  for (int i = 0; i < 200 && access(board_socket.c_str(), F_OK) != 0 && emulator.Running(); ++i) usleep(50000);
  ASSERT_EQ(access(board_socket.c_str(), F_OK), 0) << "robot_emulator did not start\n" << Logs();
  process::ChildProcess bridge(network_->InPc(Rt(25, {HW_BRIDGE, "--can-socket", board_socket, "--lcm-url", kLcmUrl})),
                               dir_ + "/hw_bridge.log");
  process::ChildProcess estimator(network_->InPc(Rt(20, {ESTIMATOR, "--lcm-url", kLcmUrl})), dir_ + "/estimator.log");
  process::ChildProcess controller(
      network_->InPc(Rt(20, {CONTROLLER, "--config", CONTROLLER_CONFIG, "--lcm-url", kLcmUrl})),
      dir_ + "/controller.log");  // in damping until the operator's first command
  process::ChildProcess radio(network_->InPc(Rt(15, {OPERATOR, "--lcm-url", kLcmUrl})), dir_ + "/operator.log");
  StatusListener bridge_status(network_->pc_namespace(), kLcmUrl, "STATUS_hw_bridge");
  StatusListener operator_status(network_->pc_namespace(), kLcmUrl, "STATUS_operator");
  StatusListener controller_status(network_->pc_namespace(), kLcmUrl, "STATUS_controller");
  const std::vector<process::ChildProcess*> all = {&emulator, &bridge, &estimator, &controller, &radio};

  bool commanding = false;
  for (int i = 0; i < 600 && !commanding; ++i) {
    ASSERT_TRUE(SleepWhileAlive(0.05, all)) << "a process exited during start-up\n" << Logs();
    const auto status = bridge_status.Latest();
    commanding = status && status->detail.rfind("supervisor command", 0) == 0;
  }
  ASSERT_TRUE(commanding) << "hw_bridge never forwarded controller commands\n" << Logs();
  ASSERT_TRUE(SleepWhileAlive(1.0, all)) << Logs();
  const auto before_release = operator_status.Latest();
  ASSERT_TRUE(before_release) << "no STATUS_operator\n" << Logs();
  EXPECT_EQ(before_release->detail, "radio: stand") << "on the gantry the mode switch is at stand";
  emulator.Signal(SIGUSR2);  // lowered from the gantry: the radio's schedule starts, the switch goes to ride
  const int64_t rate_from_us = MonotonicMicros();
  const int64_t outputs_from = bridge_status.Counter("robot_outputs");
  const int64_t sends_from = bridge_status.Counter("command_sends") + bridge_status.Counter("period_sends");
  ASSERT_TRUE(SleepWhileAlive(kRideSeconds * 0.5, all)) << "a process exited while riding\n" << Logs();
  const auto riding = operator_status.Latest();
  ASSERT_TRUE(riding);
  EXPECT_EQ(riding->detail, "radio: ride");
  ASSERT_TRUE(SleepWhileAlive(kRideSeconds * 0.5 + kStandAfterRideSeconds + 0.5, all)) << Logs();
  const auto standing = operator_status.Latest();
  // The radio's every command was the controller's to take: the stand after the held course too (decoded over the
  // course's command, it once kept the course's points and was refused, leaving the stand to the operator timeout).
  const int64_t refused_commands = controller_status.Counter("operator_commands_invalid");
  const int64_t answer_p50 = bridge_status.Counter("answer_latency_p50_us");
  const int64_t answer_p99 = bridge_status.Counter("answer_latency_p99_us");
  const int64_t answer_max = bridge_status.Counter("answer_latency_max_us");
  const int64_t late_commands = bridge_status.Counter("late_commands");
  const int64_t bridge_received = bridge_status.Counter("seq_received");
  const int64_t bridge_lost = bridge_status.Counter("seq_lost");
  const int64_t robot_outputs = bridge_status.Counter("robot_outputs");
  const double rate_s = (MonotonicMicros() - rate_from_us) * 1e-6;
  const double states_per_s = (robot_outputs - outputs_from) / rate_s;
  const double sends_per_s =
      (bridge_status.Counter("command_sends") + bridge_status.Counter("period_sends") - sends_from) / rate_s;
  emulator.Signal(SIGTERM);
  ASSERT_EQ(emulator.Wait(20), 0) << Logs();
  for (process::ChildProcess* p : {&radio, &controller, &estimator, &bridge}) p->Signal(SIGTERM);

  const YAML::Node summary = YAML::LoadFile(summary_path);
  TraceTable table;
  std::string error;
  ASSERT_TRUE(ReadTraceCsv(trace_path, &table, &error)) << error;
  const TraceAnalysis trace(table, SupervisorDamping());
  ASSERT_TRUE(trace.complete());
  const TraceColumns& c = trace.columns();
  const int64_t release_us = summary["release_us"].as<int64_t>();
  const size_t release_row = trace.RowAt(release_us);
  ASSERT_LT(release_row + 1, trace.size());
  const double z0 = trace.Value(release_row, c.pelvis_z), x0 = trace.Value(release_row, c.board_x);
  const int64_t stand_us = release_us + static_cast<int64_t>(kRideSeconds * 1e6);
  const int64_t end_us = stand_us + static_cast<int64_t>(kStandAfterRideSeconds * 1e6);
  ASSERT_GE(trace.Time(trace.size() - 1), end_us) << "the trace ends before the stand phase";

  // The SIL metrics on the robot's ground truth: board speed every 10 ms (over the 10 ms before), drift across the
  // initial direction of travel (+y, as the scene starts), the fall rule; windows from the release.
  double speed_sum = 0, speed_sq = 0, lateral_drift = 0, fall_time_s = -1;
  size_t n_last10 = 0, robot_timeouts = 0;
  const size_t step = 20;  // trace rows per 10 ms
  for (size_t i = release_row + step; i < trace.size() && trace.Time(i) < end_us; i += step) {
    const double t = (trace.Time(i) - release_us) * 1e-6;
    const double dt = (trace.Time(i) - trace.Time(i - step)) * 1e-6;
    const double speed = std::hypot(trace.Value(i, c.board_x) - trace.Value(i - step, c.board_x),
                                    trace.Value(i, c.board_y) - trace.Value(i - step, c.board_y)) /
                         std::max(dt, 1e-6);
    if (fall_time_s < 0 && trace.Value(i, c.pelvis_z) < z0 - kFallDrop) fall_time_s = t;
    if (trace.Time(i) >= stand_us) continue;
    lateral_drift = std::max(lateral_drift, std::fabs(trace.Value(i, c.board_x) - x0));
    if (t >= kRideSeconds - 10.0) {
      speed_sum += speed;
      speed_sq += (speed - kRideSpeed) * (speed - kRideSpeed);
      ++n_last10;
    }
  }
  for (size_t i = release_row + 1; i < trace.size() && trace.Time(i) < end_us; ++i) {
    if (trace.Value(i, c.state) == 2 && trace.Value(i - 1, c.state) != 2) ++robot_timeouts;
  }
  ASSERT_GT(n_last10, 100u) << "the last 10 s of the ride are missing from the trace";
  const double mean_speed = speed_sum / n_last10, rms_error = std::sqrt(speed_sq / n_last10);
  // At rest after the switch: from the first 100 ms window below kRestSpeed after which every window stays below.
  double rest_after_s = -1;
  const size_t window = 200;  // trace rows per 100 ms
  for (size_t i = trace.RowAt(stand_us) + window; i < trace.size() && trace.Time(i) < end_us; i += window) {
    const double speed = std::hypot(trace.Value(i, c.board_x) - trace.Value(i - window, c.board_x),
                                    trace.Value(i, c.board_y) - trace.Value(i - window, c.board_y)) /
                         std::max((trace.Time(i) - trace.Time(i - window)) * 1e-6, 1e-6);
    if (speed >= kRestSpeed) {
      rest_after_s = -1;
    } else if (rest_after_s < 0) {
      rest_after_s = (trace.Time(i) - stand_us) * 1e-6;
    }
  }
  const double end_speed = std::hypot(
      trace.Value(trace.RowAt(end_us), c.board_x) - trace.Value(trace.RowAt(end_us - 10000), c.board_x),
      trace.Value(trace.RowAt(end_us), c.board_y) - trace.Value(trace.RowAt(end_us - 10000), c.board_y)) / 0.01;
  std::printf("HIL ride: mean speed last 10 s %.4f m/s, RMS error %.4f m/s, lateral drift %.4f m, fell %s, "
              "board speed %.3f m/s %.0f s after the switch to stand, at rest (< %.2f m/s) %.1f s after it, "
              "robot timeouts %zu, late cycles %s (max %s us)\n",
              mean_speed, rms_error, lateral_drift, fall_time_s < 0 ? "no" : std::to_string(fall_time_s).c_str(),
              end_speed, kStandAfterRideSeconds, kRestSpeed, rest_after_s, robot_timeouts,
              summary["late_cycles"].as<std::string>().c_str(), summary["max_late_us"].as<std::string>().c_str());
  std::printf("HIL ride: over %.1f s of riding hw_bridge took %.0f state packets/s from the robot and sent %.0f "
              "command datagrams/s\n", rate_s, states_per_s, sends_per_s);
  std::printf("HIL ride: hw_bridge answer latency p50 %lld p99 %lld max %lld us, late commands %lld of %lld "
              "samples, header received %lld lost %lld; robot cycles with a command %s of %s\n",
              static_cast<long long>(answer_p50), static_cast<long long>(answer_p99),
              static_cast<long long>(answer_max), static_cast<long long>(late_commands),
              static_cast<long long>(robot_outputs), static_cast<long long>(bridge_received),
              static_cast<long long>(bridge_lost), summary["cycles_with_command"].as<std::string>().c_str(),
              summary["cycles"].as<std::string>().c_str());

  EXPECT_LT(fall_time_s, 0) << "fell at " << fall_time_s << " s after the release";
  EXPECT_NEAR(mean_speed, kRideSpeed, 0.05);
  EXPECT_LT(rms_error, 0.05);
  EXPECT_LT(lateral_drift, 0.2);
  EXPECT_GE(rest_after_s, 0) << "the board was not braked to rest after the switch to stand (" << end_speed
                             << " m/s at the end)";
  EXPECT_LE(rest_after_s, kRestWithinSeconds);
  // The robot's 2 kHz stream both ways: a state every 0.5 ms whether or not a command came, one datagram per state.
  EXPECT_NEAR(states_per_s, 2000, 100);
  EXPECT_NEAR(sends_per_s, 2000, 100);
  ASSERT_TRUE(standing);
  EXPECT_EQ(standing->detail, "radio: stand") << "the switch to stand reached the operator";
  EXPECT_EQ(refused_commands, 0) << "the controller refused radio commands as invalid";
  EXPECT_LE(robot_timeouts, 2u) << "the robot's own input timeout fired while the stack was up";
  if (HasFailure()) std::fputs(Logs().c_str(), stdout);
}

}  // namespace
}  // namespace csb::hil
