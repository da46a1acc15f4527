// mission: plays a scenario spec's operator part (speed, heading law, path; a goal is planned first) against the
// stack that is running, simulated or real, and leaves the robot standing when the spec's time is up, on Ctrl-C,
// or when a process reports a fault. Exit codes: 0 done or stopped, 2 bad spec or flags, 3 transport, 4 no
// board state (the estimator is gone).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/parse_flags.h>
#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/monotonic_clock.h>
#include <csb/stop_signal.h>

#include "mission_player.h"
#include "scenario_spec_file.h"

int main(int argc, char** argv) {
  CLI::App app{"mission: a scenario spec's operator commands against the running stack"};
  std::string spec_file, url = csb::channel::kDefaultLcmUrl;
  double give_up_s = 1.0;
  app.add_option("spec", spec_file, "scenario spec (YAML)")->required();
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--give-up", give_up_s, "stand and exit 4 after this long without a board state (s)")
      ->check(CLI::PositiveNumber);
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;

  csb::scenario::ScenarioSpec spec;
  try {
    spec = csb::scenario::LoadScenarioSpecFile(spec_file);
    csb::scenario::PreparePath(&spec);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mission: %s\n", e.what());
    return 2;
  }
  csb::Lcm lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "mission: cannot open LCM at %s\n", url.c_str());
    return 3;
  }
  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();

  csb::scenario::MissionPlayer player(spec, -1);
  int64_t last_board_us = csb::MonotonicMicros();
  auto publish = [&lcm](const csb::operator_command_t& c) { lcm.publish(csb::channel::kOperatorCommand, &c); };
  csb::CheckedSubscription<csb::board_state_t> board_sub(&lcm, csb::channel::kBoardState, [&](const csb::board_state_t& b) {
    last_board_us = csb::MonotonicMicros();
    csb::operator_command_t command;
    if (player.OnBoard(b, &command)) publish(command);
  });
  std::vector<std::unique_ptr<csb::CheckedSubscription<csb::process_status_t>>> status_subs;
  for (const char* process : {"controller", "estimator", "sim_bridge", "hw_bridge"})
    status_subs.push_back(std::make_unique<csb::CheckedSubscription<csb::process_status_t>>(
        &lcm, std::string(csb::channel::kStatusPrefix) + process,
        [&player](const csb::process_status_t& s) { player.OnStatus(s); }));

  std::fprintf(stderr, "mission: %s, %.1f s\n", spec.name.c_str(), spec.duration_s);
  int rc = 0;
  while (!player.over()) {
    if (csb::HandleAvailable(&lcm, 20) < 0) {  // a Ctrl-C interrupting the wait is no failure: the flag below
      player.Stop("LCM failed");
      rc = 3;
    }
    if (csb::StopRequested(stop)) player.Stop("stopped by the operator");
    if ((csb::MonotonicMicros() - last_board_us) * 1e-6 > give_up_s) {
      player.Stop("no board state for " + std::to_string(give_up_s) + " s");
      rc = 4;
    }
  }
  // Stand: sent a few times, stamped with the last board time, since a single datagram may be lost.
  for (int i = 0; i < 5; ++i) {
    csb::operator_command_t stand = player.CommandAt(player.time());
    stand.utime = player.board().utime;
    publish(stand);
    csb::HandleAvailable(&lcm, 20);
  }
  std::fprintf(stderr, "mission: %s at t = %.2f s; standing\n", player.over_reason().c_str(), player.time());
  return rc;
}
