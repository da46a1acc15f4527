#include "scenario_runner.h"

#include "report_directory.h"
#include "mission_player.h"

#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <memory>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <yaml-cpp/yaml.h>

#include <csb/cassie_board_sim/model_variation_file.h>
#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/mujoco/mujoco_handles.h>
#include <csb/yaml_file.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/log_recorder.h>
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
        truth_sub_(lcm, channel::kGroundTruth, [this](const ground_truth_t& t) { OnTruth(t); },
                   kRecordingQueueCapacity),
        status_subs_{{{lcm, "STATUS_sim_bridge", [metrics](const process_status_t& s) { metrics->OnStatus(s); }},
                      {lcm, "STATUS_controller", [metrics](const process_status_t& s) { metrics->OnStatus(s); }},
                      {lcm, "STATUS_estimator", [metrics](const process_status_t& s) { metrics->OnStatus(s); }}}} {
    // Ground truth has variable-length arrays: decoded with bounded counts. Every sample is recorded, however far
    // behind the runner falls (kRecordingQueueCapacity).
    for (lcm::Subscription* s : {lcm->subscribe(channel::kBoardState, &Operator::OnBoard, this),
                                 lcm->subscribe(channel::kControllerDebug, &Operator::OnDebug, this),
                                 lcm->subscribe(channel::kMotorCommand, &Operator::OnCommand, this),
                                 lcm->subscribe(channel::kRobotState, &Operator::OnRobot, this)})
      if (s != nullptr) s->setQueueCapacity(kRecordingQueueCapacity);
  }
  void PublishFor(double t) {
    const operator_command_t cmd = player_.CommandAt(t);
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
    operator_command_t cmd;  // the spec's command at 50 Hz of simulated time, as tools/mission plays it
    if (player_.OnBoard(*b, &cmd)) lcm_->publish(channel::kOperatorCommand, &cmd);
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
  MissionPlayer player_{spec_, 0};
};

std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A copy of the controller config with the scenario's friction coefficient, scaled by the config's margin.
std::string WriteControllerConfig(const RunnerOptions& o, const ScenarioSpec& spec) {
  const YamlFile file = YamlFile::Load(o.controller_config);
  const double margin = file.Number("contact.friction_margin", 0.1, 1.0);
  YAML::Node cfg = YAML::Clone(file.root());
  cfg["contact"]["friction_coefficient"] = spec.friction_coefficient * margin;
  std::string urdf = cfg["urdf_path"].as<std::string>();
  if (!urdf.empty() && urdf[0] != '/') {
    const size_t slash = o.controller_config.find_last_of('/');
    cfg["urdf_path"] = o.controller_config.substr(0, slash + 1) + urdf;
  }
  const std::string path = o.out_dir + "/controller.yaml";
  std::ofstream(path) << cfg << "\n";
  return path;
}

// The priorities of a real-time run, as on the robot: the robot (sim_bridge) above the estimator and the
// controller, which answer it, and the runner (the operator, the report and the log) below them, so that neither
// its logging nor its report delays a sample or its answer. `base` is the estimator's and the controller's.
struct RealtimePriorities {
  int robot, loop, runner;
};
RealtimePriorities PrioritiesAround(int base) {
  if (base <= 0) return {0, 0, 0};
  return {std::min(base + 5, 99), base, std::max(base - 10, 1)};
}

// Real-time runs: the runner and every process it starts (they inherit its policy) under SCHED_FIFO, as on the
// robot's computer. Without it, five processes on two cores miss about half of the 2 kHz deadlines to the
// time-sharing scheduler. Without the privilege the run goes on time-shared, and says so once.
void EnterRealtimeScheduling(int priority) {
  static bool refused = false;
  if (priority <= 0 || refused) return;
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    refused = true;
    std::fprintf(stderr, "scenario: SCHED_FIFO %d refused (%s): running time-shared, expect missed deadlines\n",
                 priority, std::strerror(errno));
  }
}

// A process of the run, with the name the report gives it and its log.
struct RunProcess {
  std::string name, log;
  std::unique_ptr<ChildProcess> child;
};

RunProcess Start(const std::string& name, const std::vector<std::string>& argv, const std::string& out_dir) {
  RunProcess p{name, out_dir + "/" + name + ".log", nullptr};
  p.child = std::make_unique<ChildProcess>(argv, p.log);
  return p;
}

// Says which process failed and what it last said; returns the runner's exit code for it. A process that refused
// its own arguments or files (exit 2, or CLI11's 100-114 for a flag it could not parse) makes the run a bad
// configuration (e.g. a bad --fault-proxy argument).
RunOutcome ReportFailure(const RunProcess& p, int rc) {
  std::string said = LastLogLine(p.log);
  if (said.empty()) said = "(nothing in " + p.log + ")";
  if (!p.child->started()) {
    std::fprintf(stderr, "scenario: cannot run %s: %s\n", p.name.c_str(), std::strerror(p.child->exec_error()));
    return kBadConfiguration;
  }
  std::fprintf(stderr, "scenario: %s exited with %d: %s\n", p.name.c_str(), rc, said.c_str());
  const bool refused_its_flags = rc == 2 || (rc >= 100 && rc <= 114);
  return refused_its_flags ? kBadConfiguration : kProcessFailed;
}

// The first of the helpers that is no longer running, or nullptr.
const RunProcess* FirstStopped(std::vector<RunProcess>& helpers, int* rc) {
  for (RunProcess& h : helpers) {
    if (!h.child->Running()) {
      *rc = h.child->Wait(0);
      return &h;
    }
  }
  return nullptr;
}

// Listens while they stop, so that their final statuses (the last counters) reach the metrics.
void StopAll(std::vector<RunProcess>& helpers, lcm::LCM* lcm = nullptr) {
  for (auto& h : helpers) h.child->Signal(SIGINT);
  const int64_t give_up = MonotonicMicros() + 3'000'000;
  for (auto& h : helpers) {
    while (lcm != nullptr && h.child->Running() && MonotonicMicros() < give_up) HandleAvailable(lcm, 5);
    h.child->Wait(3);
  }
  if (lcm != nullptr) HandleAvailable(lcm, 5);
}

// Any start but the scene's own (0, 0), heading pi/2, is passed on; the scene's is not named on the command line.
bool HasStartPose(const ScenarioSpec& spec) {
  return spec.initial_x != 0.0 || spec.initial_y != 0.0 || std::fabs(spec.initial_heading - M_PI / 2) > 1e-9;
}
std::string StartPose(const ScenarioSpec& spec) {
  return Fmt(spec.initial_x) + "," + Fmt(spec.initial_y) + "," + Fmt(spec.initial_heading);
}

std::vector<std::string> SimBridgeArgs(const ScenarioSpec& spec, const RunnerOptions& o, const std::string& scene) {
  std::vector<std::string> sim = {o.build_dir + "/sim_bridge/sim_bridge", o.realtime ? "--realtime" : "--lockstep",
                                  "--lcm-url", o.lcm_url, "--scene", scene,
                                  "--duration", Fmt(spec.duration_s), "--seed", std::to_string(spec.seed)};
  if (!o.noise) sim.push_back("--no-noise");
  // The fault proxy's answers on the robot's behalf (held commands, delayed states) are timed by the samples it
  // has seen: one step per answer.
  if (!o.realtime && !o.fault_proxy_args.empty()) {
    sim.insert(sim.end(), {"--lockstep-ahead", "0"});
  } else if (!o.realtime && o.lockstep_ahead >= 0) {
    sim.insert(sim.end(), {"--lockstep-ahead", std::to_string(o.lockstep_ahead)});
  }
  sim.insert(sim.end(), {"--latency-histogram", o.out_dir + "/latency_histogram.csv"});
  // The feet meet the pads with the scenario's friction in the simulation too, not only in the controller.
  const ModelVariation& v = o.variation;
  if (v.pad_friction < 0) sim.insert(sim.end(), {"--pad-friction", Fmt(spec.friction_coefficient)});
  if (spec.board_mass > 0 && v.board_mass < 0) sim.insert(sim.end(), {"--board-mass", Fmt(spec.board_mass)});
  if (std::isnan(v.rolling_resistance))
    sim.insert(sim.end(), {"--rolling-resistance", Fmt(spec.rolling_resistance)});
  if (spec.bindings > 0 && std::isnan(v.binding_strength))
    sim.insert(sim.end(), {"--bindings", Fmt(spec.bindings)});
  if (spec.slope != 0.0) sim.insert(sim.end(), {"--slope", Fmt(spec.slope)});
  if (spec.initial_speed != 0.0) sim.insert(sim.end(), {"--initial-speed", Fmt(spec.initial_speed)});
  if (HasStartPose(spec)) sim.insert(sim.end(), {"--initial-pose", StartPose(spec)});
  if (spec.push_start_s >= 0)
    sim.insert(sim.end(), {"--push", Fmt(spec.push_start_s) + "," + Fmt(spec.push_duration_s) + "," +
                                         Fmt(spec.push_force_x) + "," + Fmt(spec.push_force_y) + "," +
                                         Fmt(spec.push_force_z)});
  if (spec.torque_push_start_s >= 0)
    sim.insert(sim.end(), {"--push-torque", Fmt(spec.torque_push_start_s) + "," + Fmt(spec.torque_push_duration_s) +
                                                "," + Fmt(spec.torque_push[0]) + "," + Fmt(spec.torque_push[1]) + "," +
                                                Fmt(spec.torque_push[2])});
  if (spec.low_friction_start_s >= 0)
    sim.insert(sim.end(), {"--pad-friction-window", Fmt(spec.low_friction_start_s) + "," +
                                                        Fmt(spec.low_friction_duration_s) + "," +
                                                        Fmt(spec.low_friction_mu)});
  // A model variation: the file in the report; the values it sets are not also given as flags (they would win).
  if (!o.variation_file.empty()) sim.insert(sim.end(), {"--variation", o.variation_file});
  // The spec's obstacles become spheres of the simulated scene, written to the report (scene.xml): one list for
  // the simulation, the metrics and the plots.
  if (!spec.obstacles.empty()) {
    std::string list;
    for (const Obstacle& ob : spec.obstacles) list += Fmt(ob.x) + "," + Fmt(ob.y) + "," + Fmt(ob.radius) + ";";
    sim.insert(sim.end(), {"--obstacles", list, "--write-scene", o.out_dir + "/scene.xml"});
  }
  return sim;
}

std::vector<RunProcess> StartHelpers(const ScenarioSpec& spec, const RunnerOptions& o,
                                     const std::string& controller_config) {
  std::vector<RunProcess> helpers;
  const bool faults = !o.fault_proxy_args.empty();
  if (faults) {
    std::vector<std::string> proxy = {o.build_dir + "/tools/fault_proxy/fault_proxy", "--lcm-url", o.lcm_url,
                                      "--summary", o.out_dir + "/fault_proxy.json"};
    proxy.insert(proxy.end(), o.fault_proxy_args.begin(), o.fault_proxy_args.end());
    helpers.push_back(Start("fault_proxy", proxy, o.out_dir));
  }
  std::vector<std::string> est = {o.build_dir + "/estimator/estimator", "--lcm-url", o.lcm_url};
  if (o.from_truth) est.push_back("--from-truth");
  // sim_bridge samples the board with every second robot sample: the estimator pairs them by seq.
  if (!o.from_truth) est.insert(est.end(), {"--board-every", "2"});
  // The estimator dead-reckons the board from where sim_bridge puts it.
  if (HasStartPose(spec) && !o.from_truth) est.insert(est.end(), {"--initial-pose", StartPose(spec)});
  if (faults) est.insert(est.end(), {"--input-channel-prefix", "FAULT_"});
  helpers.push_back(Start("estimator", est, o.out_dir));
  const char* mode = spec.ride ? "ride" : "stand";
  std::vector<std::string> ctl = {o.build_dir + "/controller/controller", "--lcm-url", o.lcm_url, "--config",
                                  controller_config, "--mode", mode};
  if (faults) ctl.insert(ctl.end(), {"--state-channel-prefix", "FAULT_"});
  if (spec.bindings > 0) ctl.push_back("--bindings");  // the controller's limits for feet held to the pads
  // Lockstep without a fault proxy loses no board state on purpose: the controller waits long for a late one (over
  // mpudpm LCM's receive thread may hand it over more than 1 ms after its robot state on a loaded machine).
  if (!o.realtime && !faults) ctl.insert(ctl.end(), {"--board-wait-ms", "50"});
  if (!o.snakeboard_params.empty()) ctl.insert(ctl.end(), {"--snakeboard-params", o.snakeboard_params});
  helpers.push_back(Start("controller", ctl, o.out_dir));
  return helpers;
}

void PrintProgress(const ScenarioSpec& spec, const Operator& op) {
  const ground_truth_t& t = op.truth();
  std::fprintf(stderr, "[%s] t = %5.1f / %.0f s  speed %.2f m/s  board (%.2f, %.2f)  pelvis z %.3f m\n",
               spec.name.c_str(), op.sim_time(), spec.duration_s, SignedBoardSpeed(t), t.board_planar[0],
               t.board_planar[1], t.pelvis_position[2]);
}

// Every process of the run (and the runner) reads LCM with a receive buffer of 4 MB instead of the kernel's
// default 208 kB (about 60 ground-truth messages, 10 lockstep steps): lockstep does not wait for the runner, and
// on a loaded machine a runner that lost ground truth reported other peaks and another sample grid than a run it
// saw whole (a sweep's tables then differed from a local run of the same runs); a lost message in the loop costs a
// 200 ms resend.
RunnerOptions WithLargeReceiveBuffers(RunnerOptions o) {
  constexpr const char* kOption = "recv_buf_size=4194304";
  const bool udp = o.lcm_url.rfind("udpm://", 0) == 0 || o.lcm_url.rfind("mpudpm://", 0) == 0;
  if (!udp || o.lcm_url.find("recv_buf_size=") != std::string::npos) return o;
  o.lcm_url += (o.lcm_url.find('?') == std::string::npos ? "?" : "&") + std::string(kOption);
  return o;
}

void DrawFigures(const RunnerOptions& o) {
  if (o.plot_script.empty() || access(o.plot_script.c_str(), R_OK) != 0) return;
  const std::string cmd = "'" + o.plot_script + "' '" + o.out_dir + "' > '" + o.out_dir + "/plot.log' 2>&1";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "scenario: plotting failed, see plot.log\n");
}

}  // namespace

bool DrawVariation(const ScenarioSpec& spec, const std::string& model_dir, uint64_t seed, ModelVariation* v,
                   std::string* error) {
  const MjModelPtr model = LoadMjModel(model_dir + "/" + spec.scene, error);
  if (!model) return false;
  *v = DrawModelVariation(model.get(), seed);
  return true;
}

RunOutcome RunScenario(const ScenarioSpec& spec, const RunnerOptions& options, RunMetrics* out) {
  RunnerOptions o = WithLargeReceiveBuffers(options);
  std::string error;
  if (!PrepareReportDirectory(o.out_dir, o.overwrite, &error)) {
    std::fprintf(stderr, "scenario: %s\n", error.c_str());
    return kBadConfiguration;
  }
  if (o.has_variation) {
    // The variation of the run, as the file sim_bridge reads and `scenario --variation` takes back.
    o.variation_file = o.out_dir + "/variation.yaml";
    std::ofstream file(o.variation_file);
    file << "# The model variation of this run (docs/campaigns.md): scenario ... --variation " << o.variation_file
         << "\n" << ModelVariationYaml(o.variation, o.variation_seed);
    if (!file) {
      std::fprintf(stderr, "scenario: cannot write '%s'\n", o.variation_file.c_str());
      return kBadConfiguration;
    }
  }
  const std::string scene = o.model_dir + "/" + spec.scene;
  if (access(scene.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "scenario: no scene file '%s'\n", scene.c_str());
    return kBadConfiguration;
  }
  const RealtimePriorities priorities = PrioritiesAround(o.realtime ? o.realtime_priority : 0);
  EnterRealtimeScheduling(priorities.loop);  // inherited by the estimator, the controller and the proxy
  MetricsAccumulator metrics(spec);
  if (o.has_variation) metrics.SetVariationJson(ModelVariationJson(o.variation, o.variation_seed));
  // With obstacles sim_bridge writes the scene it simulates into the report: that is the scene of the run.
  metrics.SetSceneFile(spec.obstacles.empty() ? scene : o.out_dir + "/scene.xml");
  if (!spec.path.empty()) {
    std::ofstream path_csv(o.out_dir + "/path.csv");  // the path ridden, for the plots
    path_csv << "x,y\n";
    for (const auto& p : spec.path) path_csv << Fmt(p.x) << "," << Fmt(p.y) << "\n";
  }
  if (!metrics.OpenCsv(o.out_dir + "/timeseries.csv")) {
    std::fprintf(stderr, "scenario: cannot write to '%s'\n", o.out_dir.c_str());
    return kBadConfiguration;
  }
  std::string controller_config;
  try {
    controller_config = WriteControllerConfig(o, spec);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario: controller config '%s': %s\n", o.controller_config.c_str(), e.what());
    return kBadConfiguration;
  }
  csb::Lcm lcm(o.lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "scenario: cannot open LCM at %s\n", o.lcm_url.c_str());
    return kProcessFailed;
  }
  Operator op(&lcm, spec, &metrics);
  // The runner records run.lcmlog itself: a separate lcm-logger was a process of three threads woken by every
  // message of every channel, on two cores more CPU than the controller or the estimator (docs/realtime.md).
  std::unique_ptr<LogRecorder> log;
  if (o.record_log && !(log = LogRecorder::Open(&lcm, o.out_dir + "/run.lcmlog", StackChannels(), ".*", &error))) {
    std::fprintf(stderr, "scenario: %s\n", error.c_str());
    return kBadConfiguration;
  }

  std::vector<RunProcess> helpers = StartHelpers(spec, o, controller_config);
  usleep(300000);  // let the subscribers join the group before the first sample
  // And the estimator and the controller ready (their first heartbeat): a first sample that nobody answers is
  // resent, and how often depends on how fast the processes start, which a lockstep run must not.
  const int64_t ready_by = MonotonicMicros() + 20'000'000;
  while (MonotonicMicros() < ready_by && (metrics.metrics().process_counters.count("controller") == 0 ||
                                          metrics.metrics().process_counters.count("estimator") == 0)) {
    HandleAvailable(&lcm, 10);
    int early_rc = 0;
    if (const RunProcess* stopped = FirstStopped(helpers, &early_rc)) {
      StopAll(helpers);
      return ReportFailure(*stopped, early_rc);
    }
  }
  int rc = 0;
  // A helper that refused its arguments has stopped by now: said at once, not after sim_bridge's give-up time.
  if (const RunProcess* stopped = FirstStopped(helpers, &rc)) {
    StopAll(helpers);
    return ReportFailure(*stopped, rc);
  }
  op.PublishFor(0.0);

  const int64_t start_us = MonotonicMicros();
  EnterRealtimeScheduling(priorities.robot);
  RunProcess sim = Start("sim_bridge", SimBridgeArgs(spec, o, scene), o.out_dir);
  EnterRealtimeScheduling(priorities.runner);
  int64_t last_progress = start_us;
  bool stopped_after_fall = false;
  const RunProcess* failed = nullptr;
  while (sim.child->Running()) {
    HandleAvailable(&lcm, 5);
    const int64_t now = MonotonicMicros();
    if (log) log->FlushIfDue(now);
    if (!o.quiet && now - last_progress > 2000000) {
      last_progress = now;
      PrintProgress(spec, op);
    }
    if (!stopped_after_fall && metrics.fell() && op.sim_time() > *metrics.metrics().fall_time_s + 1.0) {
      stopped_after_fall = true;
      sim.child->Signal(SIGTERM);  // the run is decided: no need to simulate the fall to the end
    }
    if ((failed = FirstStopped(helpers, &rc))) {
      sim.child->Signal(SIGTERM);
      break;
    }
  }
  const int sim_rc = sim.child->Wait(5);
  const double wall = (MonotonicMicros() - start_us) * 1e-6;
  for (int i = 0; i < 50; ++i) HandleAvailable(&lcm, 2);
  // sim_bridge stopping early (its peer gone) is usually a helper's failure: that one is named.
  if (!failed && sim_rc != 0 && !stopped_after_fall) failed = FirstStopped(helpers, &rc);
  StopAll(helpers, &lcm);
  if (failed) return ReportFailure(*failed, rc);
  if (!sim.child->started() || (sim_rc != 0 && !stopped_after_fall)) return ReportFailure(sim, sim_rc);
  if (!op.have_truth()) {
    std::fprintf(stderr, "scenario: the simulation produced no data; see %s\n", sim.log.c_str());
    return kProcessFailed;
  }
  metrics.Finish(wall);
  std::ofstream(o.out_dir + "/metrics.json") << metrics.ToJson();
  *out = metrics.metrics();
  DrawFigures(o);
  return metrics.fell() ? kCompletedFell : kCompletedUpright;
}

std::string SummaryLine(const ScenarioSpec& spec, const RunnerOptions& o, const RunMetrics& m) {
  char buf[512];
  std::string ending = "stayed up";
  if (m.fell) {
    std::snprintf(buf, sizeof buf, "FELL at %.2f s", *m.fall_time_s);
    ending = buf;
  }
  const double steps = static_cast<double>(std::max<int64_t>(m.simulated_steps, 1));
  std::snprintf(buf, sizeof buf,
                "%s: %.1f s simulated, %s, missed deadlines %lld, late commands %lld (%.1f %% of %lld steps), "
                "realtime factor %.2f%s\nreport: %s",
                spec.name.c_str(), m.sim_time_s, ending.c_str(), static_cast<long long>(m.missed_deadlines),
                static_cast<long long>(m.late_commands), 100.0 * m.late_commands / steps,
                static_cast<long long>(m.simulated_steps), m.realtime_factor,
                o.realtime && m.missed_deadlines > 0 ? " (real-time: the loop missed deadlines, see missed_deadlines)"
                                                     : "",
                o.out_dir.c_str());
  return buf;
}

}  // namespace csb::scenario
