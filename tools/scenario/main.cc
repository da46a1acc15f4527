// scenario: runs one of the paper's scenarios as a simulation-in-the-loop and writes its report directory.
// Exit codes: 0 completed upright, 1 completed and fell (report written), 2 bad flags or files, 3 a process failed.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <csb/parse_flags.h>


#include <csb/cassie_board_sim/model_variation_file.h>

#include "scenario.h"
#include "scenario_runner.h"
#include "scenario_spec_file.h"

int main(int argc, char** argv) {
  CLI::App app{"scenario: sim_bridge + estimator + controller over LCM, one named scenario, one report"};
  std::string name = "velocity";
  csb::scenario::RunnerOptions o;
  o.build_dir = CSB_BUILD_DIR;
  o.model_dir = CSB_MODEL_DIR;
  o.controller_config = CSB_CONTROLLER_CONFIG;
  o.plot_script = CSB_PLOT_SCRIPT;
  o.out_dir = "reports/scenario";
  double duration = -1, speed = NAN, initial_speed = NAN, mu = -1;
  bool no_lean = false, no_noise = false, no_plots = false, no_log = false;
  uint64_t seed = 1;
  app.add_option("name", name, "scenario")->check(CLI::IsMember(csb::scenario::ScenarioNames()));
  std::string spec_file;
  app.add_option("--spec", spec_file, "scenario spec file (YAML, tools/scenario/specs/); flags override it");
  app.add_option("--out", o.out_dir, "report directory (refused when not empty, unless --overwrite)");
  app.add_option("--model-dir", o.model_dir, "the scenes and the robot's MJCF (default: the installed models/)")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--overwrite", o.overwrite, "replace the files of an earlier run in --out");
  app.add_option("--duration", duration, "simulated seconds, > 0 (default: the scenario's)");
  app.add_option("--speed", speed, "desired speed, m/s, signed along the board's heading")
      ->check(CLI::Range(-1.5, 1.5));
  app.add_option("--initial-speed", initial_speed, "initial speed, m/s, signed")->check(CLI::Range(-1.5, 1.5));
  std::string profile;
  app.add_option("--speed-profile", profile, "piecewise-constant desired speed T1:V1,T2:V2,... (s:m/s)");
  std::vector<double> push;
  app.add_option("--push", push, "a push on the pelvis: START_S,DURATION_S,FORCE_N along world y (Cassie's lateral, "
                                 "the board's initial axis)")
      ->delimiter(',')
      ->expected(3);
  double slope = NAN;
  app.add_option("--slope", slope, "ground slope, rad; positive: uphill in the direction of travel")
      ->check(CLI::Range(-0.2, 0.2));
  app.add_option("--mu", mu, "friction coefficient of the feet on the pads")->check(CLI::Range(0.05, 2.0));
  double board_mass = -1;
  app.add_option("--board-mass", board_mass, "simulated board mass, kg (scene: 3.3)")->check(CLI::Range(0.1, 50.0));
  double rolling_resistance = -1;
  app.add_option("--rolling-resistance", rolling_resistance, "rolling resistance Crr of the simulated wheels, a "
                 "fraction of each wheel's load (default 0.005; 0: lossless)")
      ->check(CLI::Range(0.0, 0.1));
  double bindings = -1;
  app.add_option("--bindings", bindings, "hold the feet to the pads with bindings of this strength, N, and tell the "
                 "controller (0: the paper's friction contact, the default)")
      ->check(CLI::Range(0.0, 1e4));
  app.add_flag("--no-lean", no_lean, "do not lean into turns");
  app.add_flag("--no-noise", no_noise, "exact sensors");
  app.add_option("--seed", seed, "sensor noise seed");
  app.add_flag("--realtime", o.realtime, "sim_bridge at the 2 kHz wall clock instead of lockstep");
  app.add_option("--snakeboard-params", o.snakeboard_params,
                 "fitted snakeboard model for the controller (tools/identify)")
      ->check(CLI::ExistingFile);
  app.add_option("--lockstep-ahead", o.lockstep_ahead, "samples sim_bridge simulates ahead of the oldest "
                 "unanswered one (default: its torque delay; 0: one step per answer)")
      ->check(CLI::Range(0, 64));
  app.add_option("--rt-priority", o.realtime_priority,
                 "SCHED_FIFO priority of a real-time run's estimator and controller; sim_bridge runs 5 above, "
                 "the runner 10 below (0: time-shared)")
      ->check(CLI::Range(0, 99));
  app.add_flag("--from-truth", o.from_truth, "development only: the estimator republishes ground truth");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL");
  app.add_option("--build-dir", o.build_dir, "where the binaries are");
  app.add_option("--controller-config", o.controller_config, "controller YAML")->check(CLI::ExistingFile);
  app.add_flag("--no-plots", no_plots, "skip the figures");
  app.add_flag("--no-log", no_log, "do not record an LCM log");
  app.add_flag("--quiet", o.quiet, "no progress lines");
  std::string variation_file;
  app.add_option("--variation", variation_file, "a model variation for the simulation (YAML, docs/campaigns.md); "
                 "the controller is not told")
      ->check(CLI::ExistingFile);
  uint64_t randomize = 0;
  auto* randomize_flag = app.add_option("--randomize", randomize, "draw a model variation with this seed from the "
                                        "campaign ranges (docs/campaigns.md), written to the report as variation.yaml");
  app.get_option("--variation")->excludes(randomize_flag);
  std::string faults;
  app.add_option("--fault-proxy", faults, "run tools/fault_proxy with these arguments (e.g. \"--drop 0.1\") "
                                          "between the processes");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (app.count("--duration") && !(duration > 0 && std::isfinite(duration))) {
    std::fprintf(stderr, "scenario: --duration must be a number of seconds > 0 (got %s)\n",
                 app["--duration"]->as<std::string>().c_str());
    return csb::scenario::kBadConfiguration;
  }
  std::istringstream fault_words(faults);
  for (std::string word; fault_words >> word;) o.fault_proxy_args.push_back(word);

  csb::scenario::ScenarioSpec spec;
  try {
    spec = spec_file.empty() ? csb::scenario::NamedScenario(name) : csb::scenario::LoadScenarioSpecFile(spec_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario: %s\n", e.what());
    return 2;
  }
  if (duration > 0) spec.duration_s = duration;
  if (!std::isnan(speed)) spec.desired_speed = speed;
  if (!std::isnan(initial_speed)) spec.initial_speed = initial_speed;
  if (!std::isnan(slope)) spec.slope = slope;
  if (!push.empty()) {
    if (!(push[0] >= 0 && push[1] > 0 && std::isfinite(push[2]))) {
      std::fprintf(stderr, "scenario: --push: START >= 0, DURATION > 0 and a finite force\n");
      return 2;
    }
    spec.push_start_s = push[0], spec.push_duration_s = push[1], spec.push_force_y = push[2];
  }
  if (!profile.empty()) {
    try {
      spec.speed_profile = csb::scenario::ParseSpeedProfile(profile);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "scenario: --speed-profile: %s\n", e.what());
      return 2;
    }
  }
  if (mu > 0) spec.friction_coefficient = mu;
  if (board_mass > 0) spec.board_mass = board_mass;
  if (rolling_resistance >= 0) spec.rolling_resistance = rolling_resistance;
  if (bindings >= 0) spec.bindings = bindings;
  if (no_lean) spec.lean = false;
  if (app.count("--seed")) spec.seed = seed;
  o.noise = !no_noise && spec.noise;
  try {
    csb::scenario::PreparePath(&spec);  // a path no board can ride is refused here, before any process starts
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "scenario: %s: %s\n", spec_file.empty() ? name.c_str() : spec_file.c_str(), e.what());
    return 2;
  }
  try {
    if (!variation_file.empty()) {
      o.variation = csb::LoadModelVariationFile(variation_file, &o.variation_seed);
      o.has_variation = true;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario: --variation: %s\n", e.what());
    return 2;
  }
  if (app.count("--randomize")) {
    std::string error;
    if (!csb::scenario::DrawVariation(spec, o.model_dir, randomize, &o.variation, &error)) {
      std::fprintf(stderr, "scenario: --randomize: %s\n", error.c_str());
      return 2;
    }
    o.has_variation = true;
    o.variation_seed = randomize;
  }
  // Bindings a variation file sets are the run's bindings: the controller is told and the report says so.
  if (!std::isnan(o.variation.binding_strength)) spec.bindings = o.variation.binding_strength;
  o.record_log = !no_log;
  if (no_plots) o.plot_script.clear();

  csb::scenario::RunMetrics metrics;
  const csb::scenario::RunOutcome outcome = csb::scenario::RunScenario(spec, o, &metrics);
  if (outcome == csb::scenario::kCompletedUpright || outcome == csb::scenario::kCompletedFell)
    std::printf("%s\n", csb::scenario::SummaryLine(spec, o, metrics).c_str());
  return outcome;
}
