// Lockstep simulation is bit-identical run to run, whatever the machine's load and whatever the LCM transport: the
// same short velocity run (riding, so the operator's commands matter) once on a quiet machine over udpm (one
// socket, messages in publishing order) and once over mpudpm (one socket per channel, so a robot output may be
// read before the board sample of the same step) with two busy loops of this test's own competing for the two
// cores. The simulated truth of the report (timeseries.csv) must agree to the last printed digit.
#include <unistd.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/process/child_process.h>

namespace csb {
namespace {

// The columns of timeseries.csv that come from the simulator's ground truth (and the spec), not from messages the
// runner samples as they arrive.
const std::vector<std::string> kTruthColumns = {"t",        "x",        "y",        "theta",    "psi",
                                                "phi_b",    "phi_f",    "speed",    "speed_d",  "heading_d",
                                                "x_d",      "pelvis_z", "tilt",     "fr_true_0", "fr_true_1",
                                                "fr_true_2", "fr_true_3"};

struct ReportedRun {
  YAML::Node metrics;
  std::vector<std::string> truth_rows;  // the truth columns of each row, as printed
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

std::vector<std::string> TruthRows(const std::string& csv_path) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  std::vector<size_t> columns;
  for (const std::string& name : kTruthColumns) {
    size_t i = 0;
    while (i < header.size() && header[i] != name) ++i;
    EXPECT_LT(i, header.size()) << "no column " << name << " in " << csv_path;
    columns.push_back(i);
  }
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Split(line);
    std::string row;
    for (size_t c : columns) row += (c < cells.size() ? cells[c] : "?") + ",";
    rows.push_back(row);
  }
  return rows;
}

ReportedRun RunVelocity(const std::string& tag, const std::string& lcm_url) {
  const std::string out = ::testing::TempDir() + "determinism_" + tag + "_" + std::to_string(getpid());
  process::ChildProcess runner({CSB_SCENARIO, "velocity", "--duration", "2", "--seed", "3", "--out", out,
                                "--overwrite", "--no-plots", "--no-log", "--quiet", "--lcm-url", lcm_url},
                               out + ".log");
  const int rc = runner.Wait(300);
  EXPECT_EQ(rc, 0) << process::ReadFile(out + ".log") << process::ReadFile(out + "/sim_bridge.log");
  ReportedRun run;
  if (rc != 0) return run;
  run.metrics = YAML::LoadFile(out + "/metrics.json");
  run.truth_rows = TruthRows(out + "/timeseries.csv");
  return run;
}

// Two loops that only burn CPU, for as long as the object lives.
class CpuLoad {
 public:
  CpuLoad() {
    for (int i = 0; i < 2; ++i)
      loops_.push_back(std::make_unique<process::ChildProcess>(
          std::vector<std::string>{"/bin/sh", "-c", "while :; do :; done"}));
  }

 private:
  std::vector<std::unique_ptr<process::ChildProcess>> loops_;  // killed and reaped by their destructors
};

int64_t Counter(const YAML::Node& m, const std::string& process, const std::string& name) {
  const YAML::Node v = m["process_counters"][process][name];
  EXPECT_TRUE(v.IsDefined()) << process << " reports no " << name;
  return v.IsDefined() ? v.as<int64_t>() : -1;
}

// What would make a lockstep run depend on arrival order or wall time, if it happened: a robot state ticked without
// the board state of its sample, a robot sample estimated without its board sample, an operator command taken when
// it came rather than at its time, a lost answer replaced by the one before.
void ExpectNothingTakenOnArrival(const YAML::Node& m, const std::string& run) {
  EXPECT_EQ(Counter(m, "controller", "ticks_without_board_of_same_sample"), 0) << run;
  EXPECT_EQ(Counter(m, "estimator", "robot_samples_without_their_board_sample"), 0) << run;
  EXPECT_EQ(Counter(m, "controller", "operator_commands_taken_on_arrival"), 0) << run;
  EXPECT_EQ(Counter(m, "sim_bridge", "lockstep_lost_answers"), 0) << run;
}

TEST(LockstepDeterminism, TruthIsBitIdenticalUnderLoadAndOverOneSocketPerChannel) {
  const ReportedRun quiet = RunVelocity("udpm", "udpm://239.255.76.67:7667?ttl=0");
  ReportedRun loaded;
  {
    CpuLoad load;
    loaded = RunVelocity("mpudpm_loaded", "mpudpm://239.255.76.67:7667?ttl=0");
  }
  ASSERT_TRUE(quiet.metrics && loaded.metrics);
  ASSERT_GE(quiet.truth_rows.size(), 200u);  // 2 s at the report's 100 Hz
  ASSERT_EQ(loaded.truth_rows.size(), quiet.truth_rows.size());
  int differing = 0;
  for (size_t i = 0; i < quiet.truth_rows.size(); ++i) {
    if (loaded.truth_rows[i] == quiet.truth_rows[i]) continue;
    if (differing++ == 0)
      ADD_FAILURE() << "first differing row " << i << ":\n  udpm, quiet:    " << quiet.truth_rows[i]
                    << "\n  mpudpm, loaded: " << loaded.truth_rows[i];
  }
  EXPECT_EQ(differing, 0) << "rows of " << quiet.truth_rows.size();
  for (const char* figure : {"pelvis_height_error_max", "board_displacement_max", "lateral_drift_max"})
    EXPECT_EQ(loaded.metrics[figure].as<std::string>(), quiet.metrics[figure].as<std::string>()) << figure;
  EXPECT_EQ(loaded.metrics["simulated_steps"].as<int>(), 4000);
  // The runner saw every sample's truth (a lost one would shift its peaks, not the simulation).
  EXPECT_GE(quiet.metrics["truth_samples"].as<int>(), 4001);
  EXPECT_GE(loaded.metrics["truth_samples"].as<int>(), 4001);
  EXPECT_FALSE(loaded.metrics["fell"].as<bool>());
  ExpectNothingTakenOnArrival(quiet.metrics, "udpm, quiet");
  ExpectNothingTakenOnArrival(loaded.metrics, "mpudpm, loaded");
  std::printf("robot samples that waited for their board sample: udpm %lld, mpudpm under load %lld; resends %lld, "
              "%lld\n",
              static_cast<long long>(Counter(quiet.metrics, "estimator", "robot_samples_waited_for_board")),
              static_cast<long long>(Counter(loaded.metrics, "estimator", "robot_samples_waited_for_board")),
              static_cast<long long>(Counter(quiet.metrics, "sim_bridge", "lockstep_resends")),
              static_cast<long long>(Counter(loaded.metrics, "sim_bridge", "lockstep_resends")));
}

}  // namespace
}  // namespace csb
