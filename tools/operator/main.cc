// operator: the robot's radio (robot_output_t) -> operator_command_t for the controller. The channel map, deadband,
// limits and rate come from tools/operator/config/operator.yaml (docs/operator.md).
// Exit codes: 0 stopped by a signal, 2 bad flags or configuration, 3 LCM.
#include <csignal>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <csb/parse_flags.h>
#include "csb/channels.h"
#include "csb/stop_signal.h"
#include "operator_node.h"

int main(int argc, char** argv) {
  std::string config_path = CSB_OPERATOR_DEFAULT_CONFIG;
  std::string lcm_url = csb::channel::kDefaultLcmUrl;
  CLI::App app{"operator: the robot's radio as operator commands (damping / stand / ride, speed, turn, lean)"};
  app.add_option("--config", config_path, "radio map YAML")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM URL")->capture_default_str();
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  csb::operator_radio::RadioMapConfig config;
  try {
    config = csb::operator_radio::LoadRadioMapConfig(config_path);
  } catch (const csb::operator_radio::ConfigError& e) {
    std::fprintf(stderr, "operator: %s\n", e.what());
    return 2;
  }
  csb::Lcm lcm(lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "operator: cannot open LCM at '%s'\n", lcm_url.c_str());
    return 3;
  }
  std::fprintf(stderr, "operator: %s, %.0f Hz, channels mode %d speed %d turn %d lean %d knob %d\n",
               config_path.c_str(), config.rate_hz, config.channels.mode, config.channels.speed,
               config.channels.heading_rate, config.channels.lean, config.channels.speed_limit);
  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  csb::operator_radio::OperatorNode node(&lcm, config);
  return node.Run(stop);
}
