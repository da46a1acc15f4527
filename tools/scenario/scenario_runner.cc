#include "scenario_runner.h"

#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <yaml-cpp/yaml.h>

#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/process/child_process.h>

namespace csb::scenario {
namespace {

using process::ChildProcess;

class Operator {
 public:
  Operator(lcm::LCM* lcm, const ScenarioSpec& spec, MetricsAccumulator* metrics)
      : lcm_(lcm),
        spec_(spec),
        metrics_(metrics),
        truth_sub_(lcm, channel::kGroundTruth, [this](const ground_truth_t& t) { OnTruth(t); }),
        status_subs_{{{lcm, "STATUS_sim_bridge", [metrics](const process_status_t& s) { metrics->OnStatus(s); }},
                      {lcm, "STATUS_controller", [metrics](const process_status_t& s) { metrics->OnStatus(s); }},
                      {lcm, "STATUS_estimator", [metrics](const process_status_t& s) { metrics->OnStatus(s); }}}} {
    // Ground truth has variable-length arrays: decoded with bounded counts.
    lcm->subscribe(channel::kBoardState, &Operator::OnBoard, this);
    lcm->subscribe(channel::kControllerDebug, &Operator::OnDebug, this);
    lcm->subscribe(channel::kMotorCommand, &Operator::OnCommand, this);
    lcm->subscribe(channel::kRobotState, &Operator::OnRobot, this);
  }
  void PublishFor(double t) {
    const operator_command_t cmd = OperatorCommandAt(spec_, t, board_);
    lcm_->publish(channel::kOperatorCommand, &cmd);
  }
  double sim_time() const { return sim_time_; }
  bool have_truth() const { return have_truth_; }
  const ground_truth_t& truth() const { return truth_; }

 private:
  void OnTruth(const ground_truth_t& t) {
    truth_ = t;
    have_truth_ = true;
    sim_time_ = t.utime * 1e-6;
    metrics_->OnTruth(t);
  }
  void OnBoard(const lcm::ReceiveBuffer*, const std::string&, const board_state_t* b) {
    board_ = *b;
    metrics_->OnBoardEstimate(*b);
    const int64_t slot = b->utime / 20000;  // 50 Hz operator in simulated time
    if (slot != last_slot_) {
      last_slot_ = slot;
      PublishFor(b->utime * 1e-6);
    }
  }
  void OnRobot(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* r) { metrics_->OnRobotEstimate(*r); }
  void OnDebug(const lcm::ReceiveBuffer*, const std::string&, const controller_debug_t* d) { metrics_->OnDebug(*d); }
  void OnCommand(const lcm::ReceiveBuffer*, const std::string&, const motor_command_t* c) { metrics_->OnCommand(*c); }

  lcm::LCM* lcm_;
  const ScenarioSpec& spec_;
  MetricsAccumulator* metrics_;
  CheckedSubscription<ground_truth_t> truth_sub_;
  std::array<CheckedSubscription<process_status_t>, 3> status_subs_;  // the processes' counters, for the report
  board_state_t board_{};
  ground_truth_t truth_{};
  bool have_truth_ = false;
  double sim_time_ = 0;
  int64_t last_slot_ = -1;
};

std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A copy of the controller config with the scenario's friction coefficient.
std::string WriteControllerConfig(const RunnerOptions& o, const ScenarioSpec& spec) {
  YAML::Node cfg = YAML::LoadFile(o.controller_config);
  cfg["contact"]["friction_coefficient"] = spec.friction_coefficient * 0.75;  // the controller keeps a margin
  std::string urdf = cfg["urdf_path"].as<std::string>();
  if (!urdf.empty() && urdf[0] != '/') {
    const size_t slash = o.controller_config.find_last_of('/');
    cfg["urdf_path"] = o.controller_config.substr(0, slash + 1) + urdf;
  }
  const std::string path = o.out_dir + "/controller.yaml";
  std::ofstream(path) << cfg << "\n";
  return path;
}

// Real-time runs: the runner and every process it starts (they inherit it) under SCHED_FIFO, as on the robot's
// computer. Without it, five processes on two cores miss about half of the 2 kHz deadlines to the time-sharing
// scheduler; with it, under 1 %. Without the privilege the run goes on time-shared, and says so.
void EnterRealtimeScheduling(int priority) {
  if (priority <= 0) return;
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
    std::fprintf(stderr, "scenario: SCHED_FIFO %d refused (%s): running time-shared, expect missed deadlines\n",
                 priority, std::strerror(errno));
}

}  // namespace

int RunScenario(const ScenarioSpec& spec, const RunnerOptions& o, RunMetrics* out) {
  ::mkdir(o.out_dir.c_str(), 0755);
  if (o.realtime) EnterRealtimeScheduling(o.realtime_priority);
  MetricsAccumulator metrics(spec);
  if (!metrics.OpenCsv(o.out_dir + "/timeseries.csv")) {
    std::fprintf(stderr, "scenario: cannot write to '%s'\n", o.out_dir.c_str());
    return 2;
  }
  std::string controller_config;
  try {
    controller_config = WriteControllerConfig(o, spec);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario: controller config '%s': %s\n", o.controller_config.c_str(), e.what());
    return 2;
  }
  lcm::LCM lcm(o.lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "scenario: cannot open LCM at %s\n", o.lcm_url.c_str());
    return 2;
  }
  Operator op(&lcm, spec, &metrics);

  std::vector<std::unique_ptr<ChildProcess>> helpers;
  if (o.record_log)
    helpers.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/bin/lcm-logger", "--lcm-url=" + o.lcm_url, "-q", "-f", o.out_dir + "/run.lcmlog"},
        o.out_dir + "/lcm-logger.log"));
  const bool faults = !o.fault_proxy_args.empty();
  if (faults) {
    std::vector<std::string> proxy = {o.build_dir + "/tools/fault_proxy/fault_proxy", "--lcm-url", o.lcm_url,
                                      "--summary", o.out_dir + "/fault_proxy.json"};
    proxy.insert(proxy.end(), o.fault_proxy_args.begin(), o.fault_proxy_args.end());
    helpers.push_back(std::make_unique<ChildProcess>(proxy, o.out_dir + "/fault_proxy.log"));
  }
  std::vector<std::string> est = {o.build_dir + "/estimator/estimator", "--lcm-url", o.lcm_url};
  if (o.from_truth) est.push_back("--from-truth");
  if (faults) est.insert(est.end(), {"--input-channel-prefix", "FAULT_"});
  helpers.push_back(std::make_unique<ChildProcess>(est, o.out_dir + "/estimator.log"));
  const char* mode = spec.name == "stand" || spec.name == "push" ? "stand" : "ride";
  std::vector<std::string> ctl = {o.build_dir + "/controller/controller", "--lcm-url", o.lcm_url, "--config",
                                  controller_config, "--mode", mode};
  if (faults) ctl.insert(ctl.end(), {"--state-channel-prefix", "FAULT_"});
  if (!o.snakeboard_params.empty()) ctl.insert(ctl.end(), {"--snakeboard-params", o.snakeboard_params});
  helpers.push_back(std::make_unique<ChildProcess>(ctl, o.out_dir + "/controller.log"));
  usleep(300000);  // let the subscribers join the group before the first sample
  // And the estimator and the controller ready (their first heartbeat): a first sample that nobody answers is
  // resent, and how often depends on how fast the processes start, which a lockstep run must not.
  const int64_t ready_by = MonotonicMicros() + 20'000'000;
  while (MonotonicMicros() < ready_by && (metrics.metrics().process_counters.count("controller") == 0 ||
                                          metrics.metrics().process_counters.count("estimator") == 0))
    HandleAvailable(&lcm, 10);
  op.PublishFor(0.0);

  std::vector<std::string> sim = {o.build_dir + "/sim_bridge/sim_bridge", o.realtime ? "--realtime" : "--lockstep",
                                  "--lcm-url", o.lcm_url, "--scene", o.model_dir + "/" + spec.scene,
                                  "--duration", Fmt(spec.duration_s), "--seed", std::to_string(spec.seed)};
  if (!o.noise) sim.push_back("--no-noise");
  sim.insert(sim.end(), {"--latency-histogram", o.out_dir + "/latency_histogram.csv"});
  // The feet meet the pads with the scenario's friction in the simulation too, not only in the controller.
  sim.insert(sim.end(), {"--pad-friction", Fmt(spec.friction_coefficient)});
  if (spec.board_mass > 0) sim.insert(sim.end(), {"--board-mass", Fmt(spec.board_mass)});
  if (spec.slope != 0.0) sim.insert(sim.end(), {"--slope", Fmt(spec.slope)});
  if (spec.initial_speed != 0.0) sim.insert(sim.end(), {"--initial-speed", Fmt(spec.initial_speed)});
  if (spec.push_start_s >= 0)
    sim.insert(sim.end(), {"--push", Fmt(spec.push_start_s) + "," + Fmt(spec.push_duration_s) + ",0," +
                                         Fmt(spec.push_force_y) + ",0"});
  const int64_t start_us = MonotonicMicros();
  ChildProcess sim_process(sim, o.out_dir + "/sim_bridge.log");
  int64_t last_progress = start_us;
  while (sim_process.Running()) {
    HandleAvailable(&lcm, 5);
    const int64_t now = MonotonicMicros();
    if (!o.quiet && now - last_progress > 2000000) {
      last_progress = now;
      const ground_truth_t& t = op.truth();
      std::fprintf(stderr, "[%s] t = %5.1f / %.0f s  speed %.2f m/s  board (%.2f, %.2f)  pelvis z %.3f m\n",
                   spec.name.c_str(), op.sim_time(), spec.duration_s,
                   std::hypot(t.board_planar_rate[0], t.board_planar_rate[1]), t.board_planar[0], t.board_planar[1],
                   t.pelvis_position[2]);
    }
    if (metrics.fell() && op.sim_time() > metrics.metrics().fall_time_s + 1.0) {
      sim_process.Signal(SIGTERM);  // the run is decided: no need to simulate the fall to the end
    }
  }
  const int sim_rc = sim_process.Wait(5);
  const double wall = (MonotonicMicros() - start_us) * 1e-6;
  for (int i = 0; i < 50; ++i) HandleAvailable(&lcm, 2);
  for (auto& h : helpers) h->Signal(SIGINT);
  for (auto& h : helpers) h->Wait(3);
  metrics.Finish(wall);
  std::ofstream(o.out_dir + "/metrics.json") << metrics.ToJson();
  *out = metrics.metrics();
  if (!o.plot_script.empty() && access(o.plot_script.c_str(), R_OK) == 0) {
    const std::string cmd = "'" + o.plot_script + "' '" + o.out_dir + "' > '" + o.out_dir + "/plot.log' 2>&1";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "scenario: plotting failed, see plot.log\n");
  }
  if (!op.have_truth()) {
    std::fprintf(stderr, "scenario: the simulation produced no data; see %s/sim_bridge.log\n", o.out_dir.c_str());
    return 3;
  }
  if (sim_rc != 0 && !metrics.fell()) {
    std::fprintf(stderr, "scenario: sim_bridge exited with %d; see %s/sim_bridge.log\n", sim_rc, o.out_dir.c_str());
    return 3;
  }
  return 0;
}

}  // namespace csb::scenario
