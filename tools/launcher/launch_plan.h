// What `launch robot|sim` starts, in order: the LCM logger, then the stack's processes from the robot's side to
// the operator's, each with its config passed explicitly and its own log. Stopping goes in reverse order, with the
// controller put in damping before anything it depends on goes away. Pure data: the launcher and the tests use it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace csb::launch {

// Where the binaries and the files they read are: the build tree (paths compiled in) or an installed prefix.
struct Layout {
  std::string bin_dir;           // installed: every binary here; empty: the build tree's paths below
  std::string sim_bridge, hw_bridge, estimator, controller, operator_radio, lcm_logger;
  std::string model_dir, sim_config, hw_bridge_config, estimator_config, controller_config, operator_config;
  std::string urdf;
};

struct ProcessSpec {
  std::string name;                // also its STATUS_<name> heartbeat ("" when it has none: the logger)
  std::vector<std::string> argv;
  bool heartbeat = true;
};

struct LaunchOptions {
  std::string setup;                           // "robot" or "sim"
  std::string lcm_url;
  std::string run_dir;                         // logs and the LCM log go here
  std::string can_interface = "can0";          // robot: the board's CAN bus; "" with no_board
  bool no_board = false;
  std::string robot_address = "10.10.10.3", local_address = "10.10.10.100";
  std::string scene;                           // sim: "" for the flat scene
  bool viewer = false;                         // sim: sim_bridge --viewer (MuJoCo's window on $DISPLAY)
  bool lockstep = false;                       // sim: one step per controller command instead of the wall clock
  double sim_duration_s = 3600;
};

// The processes in start order; std::nullopt with the reason for an unknown setup.
std::optional<std::vector<ProcessSpec>> MakePlan(const LaunchOptions& options, const Layout& layout,
                                                 std::string* error);

// Every binary and file of the plan that does not exist, one line each ("" when all do).
std::string MissingFiles(const std::vector<ProcessSpec>& plan, const Layout& layout);

}  // namespace csb::launch
