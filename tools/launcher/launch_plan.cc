#include "launch_plan.h"

#include <unistd.h>

namespace csb::launch {

std::optional<std::vector<ProcessSpec>> MakePlan(const LaunchOptions& o, const Layout& l, std::string* error) {
  std::vector<ProcessSpec> plan;
  // tools/lcm_record, which subscribes to the stack's channels by name: over mpudpm lcm-logger's ".*" misses each
  // channel's first messages. The URL in its long form, which Debian's lcm-logger (1.3) would take too.
  plan.push_back({"lcm_logger", {l.lcm_logger, "--lcm-url=" + o.lcm_url, o.run_dir + "/run.lcmlog"}, false});
  const ProcessSpec estimator = {
      "estimator", {l.estimator, "--config", l.estimator_config, "--urdf", l.urdf, "--lcm-url", o.lcm_url}};
  if (o.setup == "sim") {
    // The simulated robot starts falling at its first step: the estimator and the controller (standing) are up
    // and heard first, so that its first sample is answered, as the robot's gantry gives them time on the robot.
    plan.push_back(estimator);
    plan.push_back({"controller",
                    {l.controller, "--config", l.controller_config, "--mode", "stand", "--lcm-url", o.lcm_url}});
    const std::string scene = o.scene.empty() ? l.model_dir + "/scene_flat.xml" : o.scene;
    // Lockstep: slower than real time where the machine cannot keep 2 kHz (software OpenGL for the viewer, a loaded
    // machine), but no command is ever late, so the robot does not fall for the machine's sake.
    std::vector<std::string> sim = {l.sim_bridge, o.lockstep ? "--lockstep" : "--realtime", "--scene", scene,
                                    "--config", l.sim_config,
                                    "--duration", std::to_string(o.sim_duration_s), "--lcm-url", o.lcm_url};
    if (o.viewer) sim.push_back("--viewer");
    plan.push_back({"sim_bridge", sim});
  } else if (o.setup == "robot") {
    std::vector<std::string> bridge = {l.hw_bridge, "--robot-address", o.robot_address, "--local-address",
                                       o.local_address, "--config", l.hw_bridge_config, "--lcm-url", o.lcm_url};
    if (o.no_board) {
      bridge.push_back("--no-board");
    } else {
      bridge.insert(bridge.end(), {"--can-interface", o.can_interface});
    }
    plan.push_back({"hw_bridge", bridge});
    plan.push_back(estimator);
    // On the robot the controller waits in damping for the operator's switch.
    plan.push_back({"controller",
                    {l.controller, "--config", l.controller_config, "--mode", "damping", "--lcm-url", o.lcm_url}});
    plan.push_back({"operator", {l.operator_radio, "--config", l.operator_config, "--lcm-url", o.lcm_url}});
  } else {
    *error = "unknown setup '" + o.setup + "': robot or sim";
    return std::nullopt;
  }
  return plan;
}

std::string MissingFiles(const std::vector<ProcessSpec>& plan, const Layout& layout) {
  std::string missing;
  for (const ProcessSpec& p : plan) {
    if (access(p.argv[0].c_str(), X_OK) != 0) missing += "  binary " + p.argv[0] + " (" + p.name + ")\n";
    for (size_t i = 1; i + 1 < p.argv.size(); ++i) {
      const std::string& flag = p.argv[i];
      if ((flag == "--config" || flag == "--scene" || flag == "--urdf") && access(p.argv[i + 1].c_str(), R_OK) != 0)
        missing += "  " + flag.substr(2) + " " + p.argv[i + 1] + " (" + p.name + ")\n";
    }
  }
  (void)layout;
  return missing;
}

}  // namespace csb::launch
