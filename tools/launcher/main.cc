// csb_launch robot|sim: starts one setup of the stack in order with its logs and the LCM logger, watches the
// heartbeats, and stops it in reverse order (the controller to damping first) on Ctrl-C. tools/launch runs it from
// the build tree; installed, it finds the binaries beside itself and the configs under ../share/cassie_snakeboard.
// Exit codes: 0 stopped by a signal, 2 bad flags or missing files, 3 a process failed, 4 a heartbeat stopped.
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <ctime>
#include <string>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <csb/parse_flags.h>
#include "csb/channels.h"
#include "csb/stop_signal.h"
#include "launch_plan.h"
#include "stack_launcher.h"

namespace {


std::string SelfDir() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return "";
  path[n] = '\0';
  std::string s(path);
  return s.substr(0, s.rfind('/'));
}

// Installed beside hw_bridge with the configs under ../share/cassie_snakeboard, or else the build tree.
csb::launch::Layout FindLayout() {
  const std::string bin = SelfDir();
  const std::string share = bin + "/../share/cassie_snakeboard";
  csb::launch::Layout l;
  if (access((bin + "/hw_bridge").c_str(), X_OK) == 0 && access((share + "/config").c_str(), R_OK) == 0) {
    l.bin_dir = bin;
    l.sim_bridge = bin + "/sim_bridge";
    l.hw_bridge = bin + "/hw_bridge";
    l.estimator = bin + "/estimator";
    l.controller = bin + "/controller";
    l.operator_radio = bin + "/operator";
    l.lcm_logger = bin + "/lcm_record";
    l.model_dir = share + "/models";
    l.urdf = share + "/models/cassie_reduced.urdf";
    l.sim_config = share + "/config/sim_bridge.yaml";
    l.hw_bridge_config = share + "/config/hw_bridge.yaml";
    l.estimator_config = share + "/config/estimator.yaml";
    l.controller_config = share + "/config/controller.yaml";
    l.operator_config = share + "/config/operator.yaml";
    return l;
  }
  l.sim_bridge = CSB_LAUNCH_SIM_BRIDGE;
  l.hw_bridge = CSB_LAUNCH_HW_BRIDGE;
  l.estimator = CSB_LAUNCH_ESTIMATOR;
  l.controller = CSB_LAUNCH_CONTROLLER;
  l.operator_radio = CSB_LAUNCH_OPERATOR;
  l.lcm_logger = CSB_LAUNCH_LCM_RECORD;
  l.model_dir = CSB_LAUNCH_SOURCE "/models";
  l.urdf = CSB_LAUNCH_SOURCE "/models/cassie_reduced.urdf";
  l.sim_config = CSB_LAUNCH_SOURCE "/sim_bridge/config/sim_bridge.yaml";
  l.hw_bridge_config = CSB_LAUNCH_SOURCE "/hw_bridge/config/hw_bridge.yaml";
  l.estimator_config = CSB_LAUNCH_SOURCE "/estimator/config/estimator.yaml";
  l.controller_config = CSB_LAUNCH_SOURCE "/controller/config/controller.yaml";
  l.operator_config = CSB_LAUNCH_SOURCE "/tools/operator/config/operator.yaml";
  return l;
}

std::string DefaultRunDir(const std::string& setup) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d_%H%M%S", std::localtime(&now));
  return "runs/" + setup + "_" + stamp;
}

}  // namespace

int main(int argc, char** argv) {
  csb::launch::LaunchOptions o;
  o.lcm_url = csb::channel::kDefaultLcmUrl;
  CLI::App app{"csb_launch: start the stack (robot: hw_bridge, estimator, controller, operator; sim: sim_bridge "
               "--realtime, estimator, controller) with logs and the LCM logger; Ctrl-C stops it"};
  app.add_option("setup", o.setup, "robot or sim")->required()->check(CLI::IsMember({"robot", "sim"}));
  app.add_option("--out", o.run_dir, "directory for the logs and run.lcmlog (default runs/<setup>_<time>)");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL")->capture_default_str();
  auto* can = app.add_option("--can-interface", o.can_interface, "robot: the board's CAN bus")->capture_default_str();
  app.add_flag("--no-board", o.no_board, "robot: run without the board's sensor node")->excludes(can);
  app.add_option("--robot-address", o.robot_address, "robot: Cassie's target PC")->capture_default_str();
  app.add_option("--local-address", o.local_address, "robot: this PC's address on the robot's network")
      ->capture_default_str();
  bool print_plan = false;
  app.add_flag("--print-plan", print_plan, "print the processes it would start, in order, and exit");
  auto* scene = app.add_option("--scene", o.scene, "sim: MJCF scene (default the flat scene)");
  auto* viewer = app.add_flag("--viewer", o.viewer, "sim: show the simulation live in MuJoCo's window (needs a display)");
  auto* lockstep = app.add_flag("--lockstep", o.lockstep,
                                "sim: one step per controller command instead of the 2 kHz wall clock (slower than "
                                "real time where the machine cannot keep up, but never a late command)");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (o.setup == "robot" && (scene->count() > 0 || viewer->count() > 0 || lockstep->count() > 0)) {
    std::fprintf(stderr, "launch: --scene, --viewer and --lockstep are for the sim setup\n");
    return 2;
  }
  if (o.setup == "sim" && (can->count() > 0 || o.no_board)) {
    std::fprintf(stderr, "launch: --can-interface and --no-board are for the robot setup\n");
    return 2;
  }
  if (o.run_dir.empty()) o.run_dir = DefaultRunDir(o.setup);
  const csb::launch::Layout layout = FindLayout();
  std::string error;
  const auto plan = csb::launch::MakePlan(o, layout, &error);
  if (!plan) {
    std::fprintf(stderr, "launch: %s\n", error.c_str());
    return 2;
  }
  if (print_plan) {
    for (const csb::launch::ProcessSpec& p : *plan) {
      std::string line = p.name + ":";
      for (const std::string& arg : p.argv) line += " " + arg;
      std::printf("%s\n", line.c_str());
    }
  }
  const std::string missing = csb::launch::MissingFiles(*plan, layout);
  if (!missing.empty()) {
    std::fprintf(stderr, "launch: missing files (build the project, or cmake --install):\n%s", missing.c_str());
    return 2;
  }
  if (print_plan) return 0;
  if (std::system(("mkdir -p '" + o.run_dir + "'").c_str()) != 0) {
    std::fprintf(stderr, "launch: cannot create %s\n", o.run_dir.c_str());
    return 2;
  }
  csb::Lcm lcm(o.lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "launch: cannot open LCM at '%s'\n", o.lcm_url.c_str());
    return 3;
  }
  std::fprintf(stderr, "launch: %s setup from %s, logs in %s\n", o.setup.c_str(),
               layout.bin_dir.empty() ? "the build tree" : layout.bin_dir.c_str(), o.run_dir.c_str());
  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  csb::launch::StackLauncher launcher(&lcm, *plan, o.run_dir);
  return launcher.Run(stop);
}
