// pd_hold: answers every robot output with a joint PD hold of the first pose; a stand-in for the controller.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/parse_flags.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/message_publisher.h>

#include "joint_pd_hold.h"

namespace {

class PdHoldNode {
 public:
  explicit PdHoldNode(lcm::LCM* lcm) : pub_(lcm, csb::channel::kMotorCommand) {
    lcm->subscribe(csb::channel::kRobotOutput, &PdHoldNode::OnOutput, this);
  }
  int64_t answered() const { return answered_; }

 private:
  void OnOutput(const lcm::ReceiveBuffer*, const std::string&, const csb::robot_output_t* msg) {
    hold_.Compute(*msg, &command_);
    pub_.Publish(command_);
    ++answered_;
  }
  csb::JointPdHold hold_;
  csb::motor_command_t command_{};
  csb::MessagePublisher<csb::motor_command_t> pub_;
  int64_t answered_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pd_hold: joint PD hold client for sim_bridge"};
  std::string url = csb::channel::kDefaultLcmUrl;
  double idle_exit_s = 3.0;
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--idle-exit", idle_exit_s, "exit after this long without robot output (s)")->check(CLI::PositiveNumber);
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  csb::Lcm lcm(url);
  csb::RequireGood(lcm, url);
  PdHoldNode node(&lcm);
  int idle_ms = 0;
  while (idle_ms < idle_exit_s * 1000) {
    const int n = csb::HandleAvailable(&lcm, 50);
    if (n < 0) return 3;
    idle_ms = n > 0 ? 0 : idle_ms + 50;
  }
  std::fprintf(stderr, "pd_hold: answered %lld outputs\n", static_cast<long long>(node.answered()));
  return 0;
}
