// lcm_record: records the stack's LCM traffic into a log in lcm-logger's format until SIGINT or SIGTERM. Unlike
// lcm-logger's ".*" it subscribes to the stack's channels by name, so that over mpudpm no channel's first
// messages are missed (csb/lcm_util/log_recorder.h). Exit codes: 0 stopped, 2 bad flags or file, 3 transport.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/log_recorder.h>
#include <csb/monotonic_clock.h>
#include <csb/parse_flags.h>
#include <csb/stop_signal.h>

int main(int argc, char** argv) {
  CLI::App app{"lcm_record: records the stack's LCM channels into a log file"};
  std::string url = csb::channel::kDefaultLcmUrl, path, others = ".*";
  std::vector<std::string> channels = csb::StackChannels();
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--channels", channels, "channels subscribed by name (default: every channel of the stack)")
      ->delimiter(',');
  app.add_option("--others", others, "regex for any other channel to record (\"\": none)");
  app.add_option("log", path, "the log file to write")->required();
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;

  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  csb::Lcm lcm(url);
  csb::RequireGood(lcm, url);
  std::string error;
  std::unique_ptr<csb::LogRecorder> recorder = csb::LogRecorder::Open(&lcm, path, channels, others, &error);
  if (!recorder) {
    std::fprintf(stderr, "lcm_record: %s\n", error.c_str());
    return 2;
  }
  while (!csb::StopRequested(stop)) {
    if (csb::HandleAvailable(&lcm, 50) < 0) {
      std::fprintf(stderr, "lcm_record: LCM error on %s\n", url.c_str());
      return 3;
    }
    recorder->FlushIfDue(csb::MonotonicMicros());
  }
  csb::HandleAvailable(&lcm, 0);  // what arrived with the stop
  std::fprintf(stderr, "lcm_record: %lld events, %lld not written\n", static_cast<long long>(recorder->events()),
               static_cast<long long>(recorder->write_errors()));
  return recorder->write_errors() == 0 ? 0 : 2;
}
