// fault_proxy: relays the stack's LCM channels under a prefix, with faults (loss, blackout, delay, frozen IMU,
// gyro bias), for the reliability tests. See docs/reliability.md.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/parse_flags.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/stop_signal.h>

#include "fault_proxy.h"

int main(int argc, char** argv) {
  namespace ch = csb::channel;
  CLI::App app{"fault_proxy: relays LCM channels as <prefix><channel>, injecting faults"};
  std::string url = ch::kDefaultLcmUrl, summary;
  csb::fault_proxy::ProxyOptions o;
  o.relayed_channels = {ch::kRobotOutput, ch::kBoardSensors, ch::kRobotState, ch::kBoardState};
  o.faulty_channels = {ch::kRobotState, ch::kBoardState};
  std::vector<double> blackout, bias;
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--prefix", o.prefix, "prefix of the republished channel names");
  app.add_option("--relay", o.relayed_channels, "channels to relay")->delimiter(',');
  app.add_option("--faulty", o.faulty_channels, "relayed channels that get loss, blackout and delay")->delimiter(',');
  app.add_option("--drop", o.plan.drop_fraction, "fraction of messages lost at random")->check(CLI::Range(0.0, 1.0));
  app.add_option("--delay-ms", o.plan.delay_ms, "added latency")->check(CLI::Range(0.0, 1000.0));
  app.add_option("--jitter-ms", o.plan.jitter_ms, "plus uniform [0, jitter)")->check(CLI::Range(0.0, 1000.0));
  app.add_option("--blackout", blackout, "START_S,DURATION_S of message time: everything lost")
      ->delimiter(',')->expected(2);
  app.add_option("--freeze-imu-at", o.plan.freeze_imu_at_s, "message time (s) from which the IMU repeats itself");
  app.add_option("--freeze-imu-for", o.plan.freeze_imu_duration_s, "how long the IMU stays frozen (s)");
  app.add_option("--gyro-bias", bias, "X,Y,Z rad/s added to the IMU gyro")->delimiter(',')->expected(3);
  app.add_option("--seed", o.plan.seed, "seed of the random loss and jitter");
  app.add_flag("--hold-commands", o.hold_commands,
               "answer each lost robot state with the controller's last command, zero torque 10 ms after it, as "
               "the robot does (for sim_bridge --lockstep)");
  app.add_flag("--message-time-delay", o.message_time_delay,
               "count --delay-ms and --jitter-ms in message time and answer every sample as the robot behind the "
               "delayed link sees it (for sim_bridge --lockstep: repeatable whatever the machine's load)");
  app.add_option("--summary", summary, "write the counters as JSON here at exit");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (blackout.size() == 2) o.plan.blackout_start_s = blackout[0], o.plan.blackout_duration_s = blackout[1];
  if (bias.size() == 3) o.plan.gyro_bias = {bias[0], bias[1], bias[2]};

  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  csb::Lcm lcm(url);
  csb::RequireGood(lcm, url);
  csb::fault_proxy::FaultProxy proxy(&lcm, o);
  const int rc = proxy.Run(stop);
  const std::string json = proxy.SummaryJson();
  std::fputs(json.c_str(), stdout);
  if (!summary.empty()) std::ofstream(summary) << json;
  return rc;
}
