// One run of the real `scenario` runner for the system tests that judge a report (the riding envelope, the lossy
// board): the runner started with the test's flags, its metrics.json read back, and the speed-step check they share.
#pragma once

#include <unistd.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb {

struct ScenarioRun {
  int exit_code = -1;
  YAML::Node metrics;
  std::string out;  // the report directory
};

// Runs `name` with `extra` flags into a fresh directory named after `prefix`. The runner exits 1 after a fall, with
// the report written: the test judges the fall from the report; any other exit, or no report, fails the test.
inline ScenarioRun RunScenario(const std::string& prefix, const std::string& name,
                               const std::vector<std::string>& extra) {
  static int count = 0;
  ScenarioRun run;
  run.out = csb::test::TempPath(prefix + "_" + name + "_" + std::to_string(count++));
  std::vector<std::string> argv = {CSB_SCENARIO, name, "--out", run.out, "--overwrite", "--no-plots", "--no-log",
                                   "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  process::ChildProcess runner(argv, run.out + ".log");
  run.exit_code = runner.Wait(900);
  if (access((run.out + "/metrics.json").c_str(), R_OK) == 0) run.metrics = YAML::LoadFile(run.out + "/metrics.json");
  if ((run.exit_code != 0 && run.exit_code != 1) || !run.metrics)
    ADD_FAILURE() << "scenario exited " << run.exit_code << "\n"
                  << process::ReadFile(run.out + ".log") << process::ReadFile(run.out + "/sim_bridge.log")
                  << process::ReadFile(run.out + "/controller.log");
  return run;
}

// Every desired-speed window of the run settled (inside 0.05 m/s of its command and stayed there) within
// `seconds` of its start.
inline void ExpectEveryStepSettledWithin(const YAML::Node& m, size_t steps, double seconds) {
  const YAML::Node list = m["speed_steps"];
  ASSERT_EQ(list.size(), steps);
  for (const auto& step : list) {
    ASSERT_FALSE(step["settle_time_s"].IsNull())
        << "the step to " << step["desired"].as<double>() << " m/s at " << step["start_s"].as<double>()
        << " s never settled";
    EXPECT_LE(step["settle_time_s"].as<double>(), seconds)
        << "the step to " << step["desired"].as<double>() << " m/s at " << step["start_s"].as<double>() << " s";
  }
}

}  // namespace csb
