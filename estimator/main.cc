// estimator: robot and board state from raw sensors over LCM (or ground truth relayed with --from-truth).
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/parse_flags.h>
#include <csb/cassie_model/cassie_model.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/stop_signal.h>

#include "csb/estimator/cassie_leg_kinematics.h"
#include "csb/estimator/estimator_config.h"
#include "csb/estimator/estimator_loop.h"
#include "csb/estimator/truth_relay_loop.h"

int main(int argc, char** argv) {
  CLI::App app{"estimator: Cassie and snakeboard state from raw sensors"};
  std::string url = csb::channel::kDefaultLcmUrl;
  std::string config_path = CSB_ESTIMATOR_CONFIG;
  std::string urdf = csb::cassie_model::DefaultReducedUrdfPath();
  bool from_truth = false;
  std::string input_prefix;
  std::vector<double> initial_pose;
  int board_every = 0;
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--config", config_path, "estimator YAML")->check(CLI::ExistingFile);
  app.add_option("--urdf", urdf, "reduced Cassie URDF")->check(CLI::ExistingFile);
  app.add_flag("--from-truth", from_truth, "republish the simulator's ground truth instead of estimating");
  app.add_option("--input-channel-prefix", input_prefix,
                 "read <prefix>CASSIE_OUTPUT and <prefix>BOARD_SENSORS (a fault-injection proxy in between)");
  // The board's position is dead-reckoned from its start: it must be where the simulator or the robot put it.
  app.add_option("--initial-pose", initial_pose, "board start pose X,Y,HEADING (m, m, rad; world) instead of the "
                 "config's start.board_pose")
      ->delimiter(',')
      ->expected(3);
  // A simulator's board samples come with its robot samples; the robot's board node has its own clock (0).
  app.add_option("--board-every", board_every, "the board is sampled with every N-th robot sample, whose seq it "
                 "carries (sim_bridge: 2): such a robot sample waits for its board sample; 0: the board's own "
                 "clock, each sample taken as it comes (the robot)")
      ->check(CLI::Range(0, 1000));
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  for (double v : initial_pose) {
    if (!(std::fabs(v) <= 1e4)) {
      std::fprintf(stderr, "estimator: --initial-pose: each of X,Y,HEADING must be finite, within +-1e4\n");
      return 2;
    }
  }

  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  csb::Lcm lcm(url);
  csb::RequireGood(lcm, url);

  if (from_truth) {
    csb::estimator::TruthRelayLoop relay(&lcm);
    return relay.Run(stop, 2.0);
  }
  try {
    csb::estimator::EstimatorConfig config = csb::estimator::LoadEstimatorConfig(config_path);
    if (!initial_pose.empty()) config.initial_board_pose << initial_pose[0], initial_pose[1], initial_pose[2];
    const csb::cassie_model::CassieModel model = csb::cassie_model::CassieModel::FromUrdfFile(urdf);
    std::fprintf(stderr, "estimator: config %s\n%s", config_path.c_str(),
                 csb::estimator::DescribeConfig(config).c_str());
    const csb::estimator::CassieLegKinematics kinematics(model);
    csb::estimator::EstimatorLoop loop(&lcm, config, kinematics, input_prefix, board_every);
    return loop.Run(stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "estimator: %s\n", e.what());
    return 2;
  }
}
