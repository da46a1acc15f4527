// controller: robot and board state in, motor torques out. The same binary drives sim_bridge and hw_bridge.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/parse_flags.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/stop_signal.h>
#include <csb/operator_command_t.hpp>

#include "csb/controller/controller_config.h"
#include "csb/controller/controller_node.h"

int main(int argc, char** argv) {
  CLI::App app{"controller: force-balance and riding controller for Cassie on the snakeboard"};
  std::string config_path = CSB_CONTROLLER_CONFIG;
  std::string url = csb::channel::kDefaultLcmUrl;
  std::string mode = "damping";
  double duration = 0;
  std::string state_prefix;
  app.add_option("--config", config_path, "controller YAML")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--mode", mode, "mode until the operator says otherwise")
      ->check(CLI::IsMember({"damping", "stand", "ride"}));
  app.add_option("--duration", duration, "exit after this many wall seconds (0: run until killed)");
  app.add_option("--state-channel-prefix", state_prefix,
                 "read robot and board state from <prefix>CASSIE_STATE and <prefix>BOARD_STATE (fault injection)");
  std::string snakeboard_params;
  app.add_option("--snakeboard-params", snakeboard_params,
                 "fitted simplified-model parameters (tools/identify); the steering geometry l is used");
  // On the robot a board state that never comes must not stall the controller; a lockstep simulation waits for
  // its answers anyway, and a longer bound keeps a board state the transport delivers late from being taken lost.
  csb::controller::NodeTiming timing;
  double board_wait_ms = 1e-3 * static_cast<double>(timing.board_wait_us);
  app.add_option("--board-wait-ms", board_wait_ms, "longest wall-clock wait of a robot state for the board state "
                 "of its sample (default 1; the scenario runner's lockstep runs: 50)")
      ->check(CLI::Range(0.0, 1000.0));
  bool bindings = false;
  app.add_flag("--bindings", bindings, "the feet are held to the pads by bindings: the config's bindings limits in "
               "place of the friction contact's");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  timing.board_wait_us = static_cast<int64_t>(std::llround(board_wait_ms * 1e3));

  csb::controller::ControllerConfig config;
  try {
    config = csb::controller::LoadControllerConfig(config_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "controller: %s\n", e.what());
    return 2;
  }
  if (bindings) csb::controller::UseBindings(&config);
  if (!snakeboard_params.empty()) {
    const std::string error = csb::controller::ApplyFittedSnakeboardParameters(snakeboard_params, &config);
    if (!error.empty()) {
      std::fprintf(stderr, "controller: %s\n", error.c_str());
      return 2;
    }
    std::fprintf(stderr, "controller: steering geometry l = %.4f m from %s\n", config.ride.half_axle_distance,
                 snakeboard_params.c_str());
  }
  const int8_t initial = mode == "stand"  ? csb::operator_command_t::MODE_STAND
                         : mode == "ride" ? csb::operator_command_t::MODE_RIDE
                                          : csb::operator_command_t::MODE_DAMPING;
  csb::Lcm lcm(url);
  csb::RequireGood(lcm, url);
  try {
    csb::controller::ControllerNode node(&lcm, config, initial, state_prefix, timing);
    return node.Run(duration, csb::InstallStopSignals());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "controller: %s\n", e.what());
    return 2;
  }
}
