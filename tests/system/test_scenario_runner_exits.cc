// The scenario runner says how a run ended and refuses what it cannot run, at once: bad flags and files exit 2
// before a simulation starts, a process that fails is named with its last error line (exit 3).
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int rc;
  std::string output;
  double wall_s;
};

std::string Scratch(const std::string& name) {
  const std::string d = csb::test::TempPath("runner_" + name);
  fs::remove_all(d);
  return d;
}

Outcome RunRunner(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv = {CSB_SCENARIO};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto start = std::chrono::steady_clock::now();
  process::ChildProcess runner(argv, log);
  const int rc = runner.Wait(120);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {rc, process::ReadFile(log), wall};
}

TEST(ScenarioRunner, AReportDirectoryHoldingARunIsRefused) {
  const std::string out = Scratch("reuse");
  fs::create_directories(out);
  std::ofstream(out + "/metrics.json") << "{\"fell\": false}\n";
  const Outcome o = RunRunner({"stand", "--out", out, "--no-plots", "--no-log"}, out + ".log");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("--overwrite"), std::string::npos) << o.output;
  EXPECT_EQ(process::ReadFile(out + "/metrics.json"), "{\"fell\": false}\n");  // the earlier run is untouched
}

TEST(ScenarioRunner, ANonPositiveDurationIsAClearError) {
  const std::string out = Scratch("duration");
  for (const char* d : {"0", "-1", "nan"}) {
    const Outcome o = RunRunner({"stand", "--out", out, "--duration", d}, out + ".log");
    EXPECT_EQ(o.rc, 2) << d << ": " << o.output;
    EXPECT_NE(o.output.find("--duration must be"), std::string::npos) << o.output;
    EXPECT_LT(o.output.size(), 200u) << o.output;  // one line, no 300-digit bound
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(ScenarioRunner, BadFlagsExitTwo) {
  const std::string out = Scratch("flags");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"cartwheel"}, {"stand", "--speed", "9"}, {"stand", "--frobnicate"},
        {"stand", "--controller-config", "/nonexistent.yaml"}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", out});
    EXPECT_EQ(RunRunner(a, out + ".log").rc, 2) << args.back();
  }
}

// A model variation the runner cannot use is refused before anything runs, naming the file and the key.
TEST(ScenarioRunner, ABadVariationExitsTwo) {
  const std::string out = Scratch("variation");
  const std::string bad = csb::test::TempPath("variation_bad.yaml");
  std::ofstream(bad) << "pad_friction: 7\n";
  const Outcome range = RunRunner({"stand", "--variation", bad, "--out", out}, out + ".log");
  EXPECT_EQ(range.rc, 2) << range.output;
  EXPECT_NE(range.output.find(bad + ": pad_friction"), std::string::npos) << range.output;
  EXPECT_EQ(RunRunner({"stand", "--variation", "/nonexistent.yaml", "--out", out}, out + ".log").rc, 2);
  const Outcome both = RunRunner({"stand", "--variation", bad, "--randomize", "3", "--out", out}, out + ".log");
  EXPECT_EQ(both.rc, 2) << both.output;
  EXPECT_FALSE(fs::exists(out + "/metrics.json"));
}

// A fault proxy that refuses its arguments stops the run at once, named, with its own error: not a 10 s hang
// ending in "sim_bridge exited with 4".
TEST(ScenarioRunner, ABadFaultProxyArgumentIsReportedAtOnce) {
  const std::string out = Scratch("proxy");
  const Outcome o =
      RunRunner({"stand", "--out", out, "--no-plots", "--no-log", "--fault-proxy", "--drop 7"}, out + ".log");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("fault_proxy exited"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("drop"), std::string::npos) << o.output;  // its own error line, quoted
  EXPECT_EQ(o.output.find("sim_bridge"), std::string::npos) << o.output;
  EXPECT_LT(o.wall_s, 5.0);
}

// A controller that dies during the run: the runner names it, quotes its last line and exits 3, with no report.
TEST(ScenarioRunner, AProcessThatFailsIsNamedWithItsLastErrorLine) {
  const std::string build = Scratch("build");
  for (const char* dir : {"sim_bridge", "estimator", "controller"}) fs::create_directories(build + "/" + dir);
  fs::create_symlink(CSB_SIM_BRIDGE, build + "/sim_bridge/sim_bridge");
  fs::create_symlink(CSB_ESTIMATOR, build + "/estimator/estimator");
  const std::string controller = build + "/controller/controller";
  std::ofstream(controller) << "#!/bin/sh\nsleep 1\necho 'controller: QP workspace exhausted' >&2\nexit 1\n";
  chmod(controller.c_str(), 0755);
  const std::string out = Scratch("failing");
  const Outcome o = RunRunner({"stand", "--out", out, "--no-plots", "--no-log", "--quiet", "--build-dir", build},
                        out + ".log");
  EXPECT_EQ(o.rc, 3) << o.output;
  EXPECT_NE(o.output.find("controller exited with 1: controller: QP workspace exhausted"), std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(out + "/metrics.json"));
  EXPECT_LT(o.wall_s, 10.0);
}

}  // namespace
}  // namespace csb
