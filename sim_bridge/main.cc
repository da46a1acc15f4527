// sim_bridge: Cassie on the snakeboard in MuJoCo, speaking the robot's messages over LCM.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/parse_flags.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/stop_signal.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "csb/cassie_board_sim/model_variation_file.h"
#include "scene_builder.h"
#include "sim_config.h"
#include "sim_loop.h"
#include "viewer.h"

namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A finite number in [lo, hi], with the bounds written as a person would (CLI11's PositiveNumber prints 1e-308).
CLI::Validator FiniteIn(double lo, double hi) {
  const std::string range = Number(lo) + " to " + Number(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < lo || v > hi)
          return "must be a number from " + range + ", got '" + text + "'";
        return std::string();
      },
      "[" + range + "]");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sim_bridge: MuJoCo simulation of Cassie on the snakeboard over LCM"};
  std::string scene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";
  std::string config = std::string(CSB_SIM_CONFIG);
  std::string url = csb::channel::kDefaultLcmUrl;
  csb::SimLoopOptions options;
  bool no_noise = false, realtime = false, viewer = false;
  std::vector<double> push;
  double initial_speed = 0.0;
  std::vector<double> initial_pose;
  app.add_option("--scene", scene, "MJCF scene file")->check(CLI::ExistingFile);
  app.add_option("--config", config, "sensor model YAML")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", url, "LCM URL");
  auto* lockstep_flag = app.add_flag("--lockstep", options.lockstep, "one step per received command (default)");
  app.add_flag("--realtime", realtime, "2 kHz wall clock, robot-like command timeout")->excludes(lockstep_flag);
  app.add_option("--duration", options.duration_s, "simulated seconds")->check(FiniteIn(0.001, 1e6));
  app.add_option("--seed", options.seed, "sensor noise seed");
  app.add_flag("--no-noise", no_noise, "exact sensors, no torque delay");
  app.add_option("--push", push, "pelvis push: START_S,DURATION_S,FX,FY,FZ (world N)")
      ->delimiter(',')
      ->expected(5)
      ->check(FiniteIn(-1e4, 1e6));
  app.add_option("--initial-speed", initial_speed, "initial speed of robot and board along the board axis (m/s)")
      ->check(FiniteIn(-2.0, 2.0));
  app.add_option("--initial-pose", initial_pose, "board start pose X,Y,HEADING (m, m, rad; world), Cassie on it "
                 "(default: the scene's 0,0,1.5708)")
      ->delimiter(',')
      ->expected(3)
      ->check(FiniteIn(-1e4, 1e4));
  app.add_option("--lockstep-ahead", options.lockstep_ahead,
                 "lockstep: samples simulated ahead of the oldest unanswered one, at most the torque delay, which "
                 "leaves every torque unchanged (default: the torque delay; 0: one step per answer)")
      ->check(CLI::Range(0, 64));
  app.add_option("--give-up", options.lockstep_give_up_s, "lockstep: exit when no command comes for this long (s)")
      ->check(FiniteIn(0.1, 3600.0));
  csb::ModelVariation variation;
  app.add_option("--pad-friction", variation.pad_friction, "friction of the feet on the pads (scene: 1.0)")
      ->check(FiniteIn(0.01, 3.0));
  app.add_option("--latency-histogram", options.latency_histogram_path,
                 "write the sample-to-command latency histogram here (CSV) at the end");
  app.add_option("--board-mass", variation.board_mass, "mass of the board with pads and wheels, kg (scene: 3.3)")
      ->check(FiniteIn(0.1, 50.0));
  app.add_option("--rolling-resistance", variation.rolling_resistance,
                 "rolling resistance Crr of the wheels, a fraction of each wheel's load (scene: 0.005; 0: lossless)")
      ->check(FiniteIn(0.0, 0.1));
  app.add_option("--bindings", variation.binding_strength,
                 "hold the feet to the pads with bindings of this strength, N (they release above it; "
                 "models/bindings.xml); 0: the paper's friction contact (scene default)")
      ->check(FiniteIn(0.0, 1e4));
  app.add_option("--slope", variation.slope, "ground slope about world x, rad; positive: uphill along the board's "
                 "initial heading (+y)")
      ->check(FiniteIn(-0.2, 0.2));
  std::string variation_file;
  app.add_option("--variation", variation_file, "a model variation (YAML, docs/campaigns.md); the flags above "
                 "override its values")
      ->check(CLI::ExistingFile);
  std::vector<double> push_torque, friction_window;
  app.add_option("--push-torque", push_torque, "pelvis torque: START_S,DURATION_S,TX,TY,TZ (world N m; a yaw push: TZ)")
      ->delimiter(',')
      ->expected(5)
      ->check(FiniteIn(-1e4, 1e6));
  app.add_option("--pad-friction-window", friction_window, "a patch of other friction: START_S,DURATION_S,MU, the "
                 "foot-pad friction MU in that window")
      ->delimiter(',')
      ->expected(3)
      ->check(FiniteIn(0.0, 1e6));
  app.add_flag("--viewer", viewer, "show the simulation live in MuJoCo's window (needs a display)");
  std::string obstacles, scene_out;
  app.add_option("--obstacles", obstacles, "spheres on the ground added to the scene: X,Y,R;X,Y,R;... (m)");
  app.add_option("--write-scene", scene_out, "where the scene with the obstacles is written (default: in /tmp)");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (realtime) options.lockstep = false;
  if (!push.empty()) {
    options.push.start_s = push[0];
    options.push.duration_s = push[1];
    for (int i = 0; i < 3; ++i) options.push.force[i] = push[2 + i];
    if (push[0] < 0 || push[1] <= 0) {
      std::fprintf(stderr, "sim_bridge: --push: START_S must be >= 0 and DURATION_S > 0\n");
      return 2;
    }
  }

  if (!push_torque.empty()) {
    options.torque_push.start_s = push_torque[0];
    options.torque_push.duration_s = push_torque[1];
    for (int i = 0; i < 3; ++i) options.torque_push.force[i] = push_torque[2 + i];
    if (push_torque[1] <= 0) {
      std::fprintf(stderr, "sim_bridge: --push-torque: DURATION_S must be > 0\n");
      return 2;
    }
  }
  if (!friction_window.empty()) {
    options.friction_window = {friction_window[0], friction_window[1], friction_window[2]};
    if (friction_window[1] <= 0 || friction_window[2] <= 0 || friction_window[2] > 3) {
      std::fprintf(stderr, "sim_bridge: --pad-friction-window: DURATION_S must be > 0 and MU in (0, 3]\n");
      return 2;
    }
  }
  try {
    options.noise = csb::LoadSensorNoiseConfig(config);
    if (!variation_file.empty()) {
      // The file's values, then every flag given on the command line over them.
      csb::ModelVariation merged = csb::LoadModelVariationFile(variation_file);
      if (app.count("--pad-friction")) merged.pad_friction = variation.pad_friction;
      if (app.count("--board-mass")) merged.board_mass = variation.board_mass;
      if (app.count("--rolling-resistance")) merged.rolling_resistance = variation.rolling_resistance;
      if (app.count("--bindings")) merged.binding_strength = variation.binding_strength;
      if (app.count("--slope")) merged.slope = variation.slope;
      variation = merged;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_bridge: %s\n", e.what());
    return 2;
  }
  if (no_noise) options.noise.enabled = false;
  const int torque_delay = options.noise.enabled ? options.noise.torque_delay_steps : 0;
  if (options.lockstep_ahead > torque_delay) {
    std::fprintf(stderr, "sim_bridge: --lockstep-ahead %d exceeds the torque delay (%d steps): answers would act "
                 "later than on the robot\n", options.lockstep_ahead, torque_delay);
    return 2;
  }

  std::string error;
  if (!obstacles.empty()) {
    std::vector<csb::SceneObstacle> spheres;
    if (scene_out.empty()) scene_out = "/tmp/sim_bridge_scene_" + std::to_string(getpid()) + ".xml";
    const double slope = std::isnan(variation.slope) ? 0.0 : variation.slope;
    if (!csb::ParseSceneObstacles(obstacles, &spheres, &error) ||
        !csb::WriteSceneWithObstacles(scene, spheres, slope, scene_out, &error)) {
      std::fprintf(stderr, "sim_bridge: --obstacles: %s\n", error.c_str());
      return 2;
    }
    scene = scene_out;
  }
  auto sim = csb::CassieBoardSim::Load(scene, &error);
  if (sim && !initial_pose.empty()) sim->SetStartPose(initial_pose[0], initial_pose[1], initial_pose[2]);
  if (!sim || !sim->ApplyVariation(variation, &error) || !sim->ResetToStandingPose(&error)) {
    std::fprintf(stderr, "sim_bridge: %s\n", error.c_str());
    return 2;
  }
  if (initial_speed != 0.0) sim->SetInitialSpeed(initial_speed);
  options.sensor_bias = {variation.gyro_bias, variation.motor_encoder_offset, variation.joint_encoder_offset};
  options.extra_delay_steps = csb::DelayStepsOf(variation, sim->model()->opt.timestep);
  const int pad_geom = mj_name2id(sim->model(), mjOBJ_GEOM, "pad_front_top");
  if (pad_geom >= 0) options.pad_friction = sim->model()->geom_friction[3 * pad_geom];
  if (pad_geom < 0 && options.friction_window.start_s >= 0) {
    std::fprintf(stderr, "sim_bridge: --pad-friction-window: the scene has no pads\n");
    return 2;
  }
  std::unique_ptr<csb::LiveViewer> live_viewer;
  if (viewer) {
    live_viewer = csb::LiveViewer::Open(sim->model(), sim->data(), csb::ViewerCamera{}, &error);
    if (!live_viewer) {
      std::fprintf(stderr, "sim_bridge: %s\n", error.c_str());
      return 2;
    }
    options.viewer_snapshot = live_viewer->snapshot();
  }
  csb::Lcm lcm(url);
  csb::RequireGood(lcm, url);
  csb::SimLoop loop(&lcm, std::move(sim), options);
  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  if (!live_viewer) return loop.Run(stop);
  return live_viewer->RunAlongside([&loop, stop] { return loop.Run(stop); });
}
