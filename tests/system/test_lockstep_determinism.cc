// A lockstep run's report is bit-identical run to run, whatever the machine's load and whatever the LCM transport:
// the same short velocity run (riding, so the operator's commands matter) once on a quiet machine over udpm (one
// socket, messages in publishing order) and once over mpudpm (one socket per channel, so a robot output may be
// read before the board sample of the same step) with two busy loops of this test's own competing for the two
// cores. Every column of timeseries.csv (the truth, and the estimate, command and controller debug of each row's
// own sample) and every figure of metrics.json but the wall-clock ones must agree to the last printed digit.
#include <unistd.h>

#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb {
namespace {

// The figures of metrics.json that are wall-clock by nature (docs/tools.md); timeseries.csv has none.
const std::set<std::string> kWallClockFigures = {"wall_time_s", "realtime_factor", "sample_to_command_latency_us",
                                                 "messages_without_sample", "process_counters"};

struct ReportedRun {
  YAML::Node metrics;
  std::string header;
  std::vector<std::string> rows;  // timeseries.csv, every column, as printed
};

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

ReportedRun RunVelocity(const std::string& tag, const std::string& lcm_url) {
  const std::string out = csb::test::TempPath("determinism_" + tag);
  process::ChildProcess runner({CSB_SCENARIO, "velocity", "--duration", "2", "--seed", "3", "--out", out,
                                "--overwrite", "--no-plots", "--no-log", "--quiet", "--lcm-url", lcm_url},
                               out + ".log");
  const int rc = runner.Wait(300);
  EXPECT_EQ(rc, 0) << process::ReadFile(out + ".log") << process::ReadFile(out + "/sim_bridge.log");
  ReportedRun run;
  if (rc != 0) return run;
  run.metrics = YAML::LoadFile(out + "/metrics.json");
  std::vector<std::string> lines = Lines(out + "/timeseries.csv");
  if (lines.empty()) return run;
  run.header = lines.front();
  run.rows.assign(lines.begin() + 1, lines.end());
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

// The first cell of the row that differs, by its column name.
std::string FirstDifference(const std::string& header, const std::string& a, const std::string& b) {
  std::stringstream names(header), ca(a), cb(b);
  for (std::string name, x, y; std::getline(names, name, ',');) {
    std::getline(ca, x, ',');
    std::getline(cb, y, ',');
    if (x != y) return name + ": " + x + " against " + y;
  }
  return "(none)";
}

TEST(LockstepDeterminism, ReportIsBitIdenticalUnderLoadAndOverOneSocketPerChannel) {
  const ReportedRun quiet = RunVelocity("udpm", "udpm://239.255.76.67:7667?ttl=0");
  ReportedRun loaded;
  {
    CpuLoad load;
    loaded = RunVelocity("mpudpm_loaded", "mpudpm://239.255.76.67:7667?ttl=0");
  }
  ASSERT_TRUE(quiet.metrics && loaded.metrics);
  ASSERT_GE(quiet.rows.size(), 200u);  // 2 s at the report's 100 Hz
  ASSERT_EQ(loaded.header, quiet.header);
  ASSERT_EQ(loaded.rows.size(), quiet.rows.size());
  int differing = 0;
  for (size_t i = 0; i < quiet.rows.size(); ++i) {
    if (loaded.rows[i] == quiet.rows[i]) continue;
    if (differing++ == 0)
      ADD_FAILURE() << "first differing row " << i << ", "
                    << FirstDifference(quiet.header, quiet.rows[i], loaded.rows[i]) << ":\n  udpm, quiet:    "
                    << quiet.rows[i] << "\n  mpudpm, loaded: " << loaded.rows[i];
  }
  EXPECT_EQ(differing, 0) << "rows of " << quiet.rows.size();
  // Every figure but the wall-clock ones, the estimator's and the pairing's counts included.
  int compared = 0;
  for (const auto& figure : quiet.metrics) {
    const std::string name = figure.first.as<std::string>();
    if (kWallClockFigures.count(name)) continue;
    ++compared;
    const YAML::Node other = loaded.metrics[name];
    EXPECT_TRUE(other.IsDefined()) << name << " missing over mpudpm";
    if (other.IsDefined()) {
      EXPECT_EQ(YAML::Dump(other), YAML::Dump(figure.second)) << name;
    }
  }
  EXPECT_GE(compared, 40);
  EXPECT_EQ(loaded.metrics.size(), quiet.metrics.size());
  EXPECT_FALSE(quiet.metrics["estimator_speed_rms_error"].IsNull());
  const YAML::Node collation = loaded.metrics["collation"];
  EXPECT_EQ(collation["samples"].as<int>(), 4001);
  for (const char* part : {"without_robot_estimate", "without_board_estimate", "without_command", "without_debug"})
    EXPECT_EQ(collation[part].as<int>(), 0) << part;
  EXPECT_EQ(loaded.metrics["simulated_steps"].as<int>(), 4000);
  // The runner saw every sample's truth once (a lost one would shift its peaks, not the simulation).
  EXPECT_EQ(quiet.metrics["truth_samples"].as<int>(), 4001);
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
