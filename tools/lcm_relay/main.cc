// lcm_relay: republishes the messages of one LCM network on another (tools/lcm-spy uses it to show the stack's
// mpudpm traffic in Java's lcm-spy, which speaks udpm only). Exit codes: 0 stopped, 2 bad flags, 3 transport.
#include <cstdio>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/parse_flags.h>
#include <csb/stop_signal.h>

#include "lcm_relay.h"

int main(int argc, char** argv) {
  CLI::App app{"lcm_relay: republishes every message of one LCM network on another"};
  std::string from = csb::channel::kDefaultLcmUrl, to = csb::channel::kSpyLcmUrl, channels = ".*";
  app.add_option("--from", from, "LCM URL to listen on (default: the stack's)");
  app.add_option("--to", to, "LCM URL to republish on (default: lcm-spy's udpm network)");
  app.add_option("--channels", channels, "channel regex to relay");
  pid_t parent = 0;
  app.add_option("--exit-with-parent", parent, "stop once process PID (this one's parent) has gone")
      ->check(CLI::PositiveNumber);
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (const std::string why = csb::lcm_relay::CheckUrls(from, to); !why.empty()) {
    std::fprintf(stderr, "lcm_relay: %s\n", why.c_str());
    return 2;
  }

  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  csb::Lcm in(from), out(to);
  csb::RequireGood(in, from);
  csb::RequireGood(out, to);
  csb::lcm_relay::LcmRelay relay(&in, &out, channels);
  while (!csb::StopRequested(stop) && (parent == 0 || getppid() == parent)) {
    if (csb::HandleAvailable(&in, 100) < 0) {
      std::fprintf(stderr, "lcm_relay: LCM error on %s\n", from.c_str());
      return 3;
    }
  }
  std::fprintf(stderr, "lcm_relay: relayed %lld messages, %lld refused\n", static_cast<long long>(relay.relayed()),
               static_cast<long long>(relay.failed()));
  return 0;
}
