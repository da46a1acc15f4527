// robot_emulator: the MuJoCo scene behind Cassie's real interfaces (UDP to the user PC, the board node's CAN frames),
// with the robot's input timeout, safe-torque-off, actuation delay and drive limits. hw_bridge talks to it as to
// the robot.
#include <sys/prctl.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <csb/parse_flags.h>
#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "csb/cassie_board_sim/model_variation_file.h"
#include "csb/robot_emulator/robot_emulator.h"
#include "csb/stop_signal.h"
#include "sim_config.h"

namespace {
volatile std::sig_atomic_t g_safe_torque_off = 0, g_release = 0;
void OnSafeTorqueOff(int) { g_safe_torque_off = 1; }
void OnRelease(int) { g_release = 1; }

int Fail(const std::string& message) {
  std::fprintf(stderr, "robot_emulator: %s\n", message.c_str());
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace csb::robot_emulator;
  std::string scene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";
  std::string sensor_config = CSB_SIM_CONFIG;
  csb::hw_bridge::UdpConfig udp{"10.10.10.100", 25001, "10.10.10.3", 25000};  // peer: the user PC; local: robot
  std::string board_socket, can_interface, summary_path, trace_path;
  EmulatorOptions options;
  bool no_noise = false;
  double trace_max_s = 120.0;
  std::vector<std::string> radio_texts;

  CLI::App app{"robot_emulator: Cassie on the snakeboard in MuJoCo, behind the robot's UDP and CAN interfaces"};
  app.add_option("--scene", scene, "MJCF scene")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--sensor-config", sensor_config, "sensor model YAML")->check(CLI::ExistingFile);
  app.add_option("--robot-address", udp.local_address, "our (the robot's) IPv4 address")->capture_default_str();
  app.add_option("--robot-port", udp.local_port, "port the commands arrive on")->capture_default_str();
  app.add_option("--pc-address", udp.robot_address, "user PC address, the only sender accepted")->capture_default_str();
  app.add_option("--pc-port", udp.robot_port, "user PC port the state goes to")->capture_default_str();
  auto* sock = app.add_option("--board-socket", board_socket, "board frames on a unix SOCK_SEQPACKET socket here");
  app.add_option("--can-interface", can_interface, "board frames on this CAN interface")->excludes(sock);
  app.add_option("--duration", options.duration_s, "wall seconds to run (0: until SIGTERM)");
  app.add_option("--hold", options.hold_s, "s on the gantry after the first command (<0: until SIGUSR2)");
  app.add_option("--safe-torque-off-after", options.safe_torque_off_after_s, "trip the switch after this many s "
                 "(SIGUSR1 trips it at any time)");
  app.add_option("--radio", radio_texts, "T:CH=V[,CH=V...]: the transmitter's channel CH (0..15, or 'signal' for "
                 "the link) at V in [-1, 1], T s after the release from the gantry; repeatable");
  app.add_option("--seed", options.seed, "sensor noise seed");
  app.add_flag("--no-noise", no_noise, "exact sensors (the actuation delay stays)");
  app.add_option("--summary", summary_path, "write the run's JSON summary here at exit");
  app.add_option("--trace", trace_path, "write a per-cycle CSV trace here at exit");
  app.add_option("--trace-max-s", trace_max_s, "seconds of trace kept in memory")->check(CLI::PositiveNumber);
  csb::ModelVariation variation;
  app.add_option("--rolling-resistance", variation.rolling_resistance,
                 "rolling resistance Crr of the wheels, a fraction of each wheel's load (scene: 0.005; 0: lossless)")
      ->check(CLI::Range(0.0, 0.1));
  app.add_option("--bindings", variation.binding_strength,
                 "hold the feet to the pads with bindings of this strength, N (they release above it; "
                 "models/bindings.xml); 0: the paper's friction contact (scene default)")
      ->check(CLI::Range(0.0, 1e4));
  std::string variation_file;
  app.add_option("--variation", variation_file, "a model variation (YAML, docs/campaigns.md); "
                 "--rolling-resistance and --bindings override its values")
      ->check(CLI::ExistingFile);
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;

  try {
    if (!variation_file.empty()) {
      csb::ModelVariation merged = csb::LoadModelVariationFile(variation_file);
      if (app.count("--rolling-resistance")) merged.rolling_resistance = variation.rolling_resistance;
      if (app.count("--bindings")) merged.binding_strength = variation.binding_strength;
      variation = merged;
    }
    options.noise = csb::LoadSensorNoiseConfig(sensor_config);
  } catch (const std::exception& e) {
    return Fail(e.what());
  }
  if (no_noise) options.noise.enabled = false;
  for (const std::string& text : radio_texts) {
    std::string radio_error;
    const auto changes = csb::robot_emulator::ParseRadioChanges(text, &radio_error);
    if (!changes) return Fail(radio_error);
    options.radio_changes.insert(options.radio_changes.end(), changes->begin(), changes->end());
  }
  if (!trace_path.empty()) options.trace_capacity = static_cast<size_t>(trace_max_s * 1e6 / options.period_us);

  std::string error;
  auto sim = csb::CassieBoardSim::Load(scene, &error);
  if (!sim || !sim->ApplyVariation(variation, &error) || !sim->ResetToStandingPose(&error)) return Fail(error);
  // The variation's sensor errors and its unknown delay (the emulator's cycle is the simulation's step).
  options.sensor_bias = {variation.gyro_bias, variation.motor_encoder_offset, variation.joint_encoder_offset};
  options.noise.torque_delay_steps += csb::DelayStepsOf(variation, sim->model()->opt.timestep);
  csb::hw_bridge::UdpTransport transport;
  if (!transport.Open(udp, &error)) return Fail(error);
  std::optional<BoardFrameSink> board;
  if (!board_socket.empty()) board = BoardFrameSink::ListenUnix(board_socket, &error);
  if (!can_interface.empty()) board = BoardFrameSink::OpenCan(can_interface, &error);
  if ((!board_socket.empty() || !can_interface.empty()) && !board) return Fail(error);

  std::fprintf(stderr, "robot_emulator: %s, robot %s:%d, user PC %s:%d, board %s, hold %g s, delay %d cycles\n",
               scene.c_str(), udp.local_address.c_str(), udp.local_port, udp.robot_address.c_str(), udp.robot_port,
               board_socket.empty() ? (can_interface.empty() ? "none" : can_interface.c_str()) : board_socket.c_str(),
               options.hold_s, options.noise.torque_delay_steps);
  prctl(PR_SET_TIMERSLACK, 1UL);  // wake-ups within ~1 us of the 0.5 ms period
  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  std::signal(SIGUSR1, OnSafeTorqueOff);
  std::signal(SIGUSR2, OnRelease);
  RobotEmulator emulator(std::move(sim), std::move(transport), std::move(board), options);
  const int rc = emulator.Run(EmulatorControls{stop, &g_safe_torque_off, &g_release});

  const std::string summary = emulator.SummaryJson();
  std::fprintf(stderr, "robot_emulator: summary\n%s", summary.c_str());
  if (!summary_path.empty()) {
    std::FILE* f = std::fopen(summary_path.c_str(), "w");
    if (!f || std::fputs(summary.c_str(), f) < 0) return Fail("cannot write " + summary_path);
    std::fclose(f);
  }
  if (!trace_path.empty() && !emulator.trace().WriteCsv(trace_path, &error)) return Fail(error);
  return rc;
}
