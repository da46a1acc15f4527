// Benchmark of the simulation: the bare mj_step rate of the scene, and the sim_bridge lockstep rate with a trivial
// client (a joint PD hold answering every sample over LCM), as steps per second and their ratio. With a display
// (DISPLAY set), the same lockstep rate and a real-time run's missed deadlines with and without --viewer.
// Run inside a private network namespace: tests/run_in_netns.sh build/tests/sim_bridge/bench_sim_bridge
// (with the viewer on a virtual display: tests/run_in_netns.sh xvfb-run -a -s "-screen 0 1280x800x24" ...)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <mujoco/mujoco.h>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/process/child_process.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "joint_pd_hold.h"

namespace {

using Clock = std::chrono::steady_clock;

double BareStepRate(const std::string& scene, int steps) {
  std::string error;
  auto sim = csb::CassieBoardSim::Load(scene, &error);
  if (!sim || !sim->ResetToStandingPose(&error)) {
    std::fprintf(stderr, "bench_sim_bridge: %s\n", error.c_str());
    return 0;
  }
  const mjModel* m = sim->model();
  mjData* d = sim->data();
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) mj_step(m, d);
  return steps / std::chrono::duration<double>(Clock::now() - start).count();
}

struct Client {
  explicit Client(lcm::LCM* l) : lcm(l) {}
  lcm::LCM* lcm;
  csb::JointPdHold hold;
  csb::motor_command_t cmd{};
  int64_t answered = 0;
  void On(const lcm::ReceiveBuffer*, const std::string&, const csb::robot_output_t* msg) {
    hold.Compute(*msg, &cmd);
    lcm->publish(csb::channel::kMotorCommand, &cmd);
    ++answered;
  }
};

struct RunFigures {
  double steps_per_s = 0;  // answered samples per wall second, from the first answer on
  long long overruns = -1;  // the real-time run's missed deadlines, from sim_bridge's final status line
};

RunFigures RunSimBridge(const std::string& scene, double duration, const std::vector<std::string>& mode) {
  const char* url = csb::channel::kDefaultLcmUrl;
  csb::Lcm lcm(url);
  if (!lcm.good()) return {};
  Client client(&lcm);
  lcm.subscribe(csb::channel::kRobotOutput, &Client::On, &client);
  char dur[32];
  std::snprintf(dur, sizeof dur, "%g", duration);
  std::vector<std::string> argv = {CSB_SIM_BRIDGE, "--no-noise", "--scene", scene, "--duration", dur, "--lcm-url", url};
  argv.insert(argv.end(), mode.begin(), mode.end());
  const std::string log = "/tmp/bench_sim_bridge.log";
  csb::process::ChildProcess sim(argv, log);
  Clock::time_point first{};
  int64_t at_first = 0;
  while (sim.Running()) {
    csb::HandleAvailable(&lcm, 1);
    if (client.answered > 0 && at_first == 0) first = Clock::now(), at_first = client.answered;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - first).count();
  RunFigures figures;
  figures.steps_per_s = (client.answered - at_first) / wall;
  const std::string text = csb::process::ReadFile(log);
  const size_t summary = text.rfind("sim_bridge: ", text.find(" steps, "));  // the loop's final line
  long long steps = 0, commands = 0, invalid = 0, stale = 0, resends = 0;
  if (summary != std::string::npos)
    std::sscanf(text.c_str() + summary, "sim_bridge: %lld steps, %lld commands, %lld invalid, %lld stale, %lld resends, "
                "%lld overruns", &steps, &commands, &invalid, &stale, &resends, &figures.overruns);
  return figures;
}

double LockstepRate(const std::string& scene, double duration) {
  return RunSimBridge(scene, duration, {"--lockstep"}).steps_per_s;
}

}  // namespace

int main() {
  const std::string scene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";
  const double bare = BareStepRate(scene, 20000);
  const double lockstep = LockstepRate(scene, 5.0);
  std::printf("mj_step (scene_flat, bare):          %10.0f steps/s  (%.2f x real time)\n", bare, bare * 0.0005);
  std::printf("sim_bridge lockstep, PD client, LCM: %10.0f steps/s  (%.2f x real time)\n", lockstep,
              lockstep * 0.0005);
  std::printf("ratio lockstep / bare:               %10.3f\n", bare > 0 ? lockstep / bare : 0.0);
  const char* display = std::getenv("DISPLAY");
  if (display && *display) {
    const double viewed = RunSimBridge(scene, 5.0, {"--lockstep", "--viewer"}).steps_per_s;
    std::printf("sim_bridge lockstep with --viewer:   %10.0f steps/s  (%.2f x without)\n", viewed,
                lockstep > 0 ? viewed / lockstep : 0.0);
    const RunFigures rt = RunSimBridge(scene, 5.0, {"--realtime"});
    const RunFigures rt_viewed = RunSimBridge(scene, 5.0, {"--realtime", "--viewer"});
    std::printf("sim_bridge --realtime, 10000 steps:  %10lld overruns without the viewer, %lld with --viewer\n",
                rt.overruns, rt_viewed.overruns);
  } else {
    std::printf("no DISPLAY: the --viewer figures need one (run under xvfb-run)\n");
  }
  return bare > 0 && lockstep > 0 ? 0 : 1;
}
