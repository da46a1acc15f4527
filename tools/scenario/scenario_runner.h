// Runs one scenario as a real simulation-in-the-loop: starts sim_bridge, the estimator and the controller as
// separate processes over LCM, plays the operator's role, records an LCM log, and writes the report directory
// (metrics.json, timeseries.csv, the processes' logs, and the plots when matplotlib is present).
#pragma once

#include <string>
#include <vector>

#include <csb/cassie_board_sim/model_variation.h>
#include <csb/channels.h>

#include "run_metrics.h"
#include "scenario.h"

namespace csb::scenario {

struct RunnerOptions {
  std::string build_dir;       // where sim_bridge/, estimator/, controller/ binaries are
  std::string model_dir;       // models/
  std::string out_dir;         // report directory (created; refused when it holds anything, unless overwrite)
  bool overwrite = false;      // a report directory that holds files: the runner's own files in it replaced
  std::string lcm_url = channel::kDefaultLcmUrl;
  std::string controller_config;  // controller YAML; the scenario's mu is written into a copy of it
  std::string plot_script;     // python script that draws the report's figures; empty: no plots
  bool from_truth = false;     // development only: the estimator republishes ground truth
  bool realtime = false;       // sim_bridge at the 2 kHz wall clock instead of lockstep
  std::string snakeboard_params;  // fitted model for the controller (tools/identify); empty: the config's
  int lockstep_ahead = -1;     // sim_bridge --lockstep-ahead; -1: its default (the torque delay)
  int realtime_priority = 20;  // SCHED_FIFO priority of the estimator and the controller when real-time
                               // (sim_bridge 5 above, the runner 10 below); 0: time-shared
  bool noise = true;
  bool record_log = true;
  bool quiet = false;
  // When set, tools/fault_proxy runs with these arguments between sim_bridge, the estimator and the controller
  // (they read its FAULT_ channels) and writes its counters to fault_proxy.json in the report directory.
  std::vector<std::string> fault_proxy_args;
  // A model variation for the simulation (scenario --variation / --randomize), written to the report directory as
  // variation.yaml and recorded in metrics.json; the controller is not told. variation_file is the path sim_bridge
  // reads (set by PrepareVariation).
  bool has_variation = false;
  ModelVariation variation;
  uint64_t variation_seed = 0;
  std::string variation_file;
};

// Draws the variation of `seed` for the spec's scene (scenario --randomize): the scene's robot bodies are loaded
// from model_dir. False with a reason when the scene cannot be loaded.
bool DrawVariation(const ScenarioSpec& spec, const std::string& model_dir, uint64_t seed, ModelVariation* v,
                   std::string* error);

// How a run ended, as the runner's exit code.
enum RunOutcome : int {
  kCompletedUpright = 0,  // the report is written
  kCompletedFell = 1,     // the report is written; metrics.json says when
  kBadConfiguration = 2,  // bad flags or files (the report directory, the controller config, a missing binary)
  kProcessFailed = 3,     // a process of the run failed: named on stderr with its last error line
};

// Runs the scenario and writes the report directory.
RunOutcome RunScenario(const ScenarioSpec& spec, const RunnerOptions& options, RunMetrics* metrics);

// The console line of a finished run: how it ended (the fall time), the missed deadlines and the late commands.
std::string SummaryLine(const ScenarioSpec& spec, const RunnerOptions& options, const RunMetrics& metrics);

}  // namespace csb::scenario
