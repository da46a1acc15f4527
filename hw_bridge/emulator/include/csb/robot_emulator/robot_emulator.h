// The robot emulator: the MuJoCo scene of sim_bridge behind the real robot's interfaces. Each 0.5 ms cycle it takes
// the newest cassie_user_in_t datagram, if one came, and sends a cassie_out_t datagram of the sensors read at the
// tick whether or not one came, with the header of the last command received, as the robot's own 2 kHz loop does
// (every second cycle the board node's four CAN frames go out too); then the command passes through the robot's
// input rules (hold, 10 ms timeout, safe-torque-off), the ~3 ms actuation delay and the speed-derated drive limits,
// and the simulation steps through the cycle.
// One thread; nothing allocates, locks or prints once Run has started.
#pragma once

#include <array>
#include <csignal>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <csb/board_sensors_t.hpp>
#include <csb/ground_truth_t.hpp>
#include <csb/robot_output_t.hpp>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "csb/cassie_robot_input.h"
#include "csb/hw_bridge/board_can_protocol.h"
#include "csb/hw_bridge/cassie_out.h"
#include "csb/hw_bridge/cassie_user_in.h"
#include "csb/hw_bridge/bridge_cycle.h"
#include "csb/hw_bridge/sequence_header.h"
#include "csb/hw_bridge/udp_transport.h"
#include "csb/robot_emulator/board_frame_sink.h"
#include "csb/robot_emulator/drive_model.h"
#include "csb/robot_emulator/emulator_trace.h"
#include "csb/robot_emulator/radio_schedule.h"
#include "csb/robot_emulator/robot_input_gate.h"
#include "csb/robot_emulator/robot_state_packet.h"
#include "sensor_model.h"

namespace csb::robot_emulator {

struct EmulatorOptions {
  int64_t period_us = 500;             // the robot's 2 kHz
  int64_t command_timeout_us = kRobotInputTimeoutUs;  // inputs zeroed after this long without a command packet
  double duration_s = 0.0;             // wall seconds to run; 0: until stopped
  // On the gantry: the simulation is paused for this long after the first command packet (packets are still
  // answered, with the frozen state), so the controller can start before the robot stands on its own; < 0: until
  // released by the controls.
  double hold_s = 0.0;
  double safe_torque_off_after_s = -1.0;  // the switch trips this long after Run starts; < 0: never by itself
  uint64_t seed = 1;
  SensorNoiseConfig noise;  // sensor imperfections; its torque_delay_steps is the actuation delay
  SensorBias sensor_bias;   // one robot's constant sensor errors (a model variation), with or without noise
  DriveLimits drives = CassieDriveLimits();
  size_t trace_capacity = 0;  // cycles recorded for the trace file
  // The operator's transmitter: channel values changed at times after the release (channel 8 below 1 engages
  // safe-torque-off, as the robot's switch does).
  std::vector<RadioChange> radio_changes;
};

// Flags the loop reads each cycle (set by signal handlers in the process).
struct EmulatorControls {
  const volatile std::sig_atomic_t* stop = nullptr;
  const volatile std::sig_atomic_t* safe_torque_off = nullptr;  // engage the switch (radio channel[8] -> 0)
  const volatile std::sig_atomic_t* release = nullptr;          // lower the robot from the gantry
};

struct EmulatorCounters {
  uint64_t cycles = 0;
  uint64_t late_cycles = 0;   // started more than one period after their slot
  int64_t max_late_us = 0;
  uint64_t replies = 0;       // state datagrams sent, one per cycle
  uint64_t cycles_with_command = 0;  // cycles that took in a command datagram
  uint64_t board_samples = 0;
  uint64_t drive_clamps = 0;  // torques cut to a drive's derated limit
};

class RobotEmulator {
 public:
  RobotEmulator(std::unique_ptr<CassieBoardSim> sim, hw_bridge::UdpTransport udp, std::optional<BoardFrameSink> board,
                const EmulatorOptions& options);
  RobotEmulator(const RobotEmulator&) = delete;
  RobotEmulator& operator=(const RobotEmulator&) = delete;

  // One robot cycle at monotonic time now_us: take the newest command, send the sensors read at this tick, then
  // step the physics through the cycle.
  void Cycle(int64_t now_us, bool safe_torque_off, bool release);

  // Cycles on an absolute 2 kHz schedule until *controls.stop or the duration. Returns 0.
  int Run(const EmulatorControls& controls);

  // Everything a test or an operator wants after a run, as JSON.
  std::string SummaryJson() const;

  const EmulatorTrace& trace() const { return trace_; }
  const RobotInputGate& input_gate() const { return gate_; }
  const EmulatorCounters& counters() const { return counters_; }
  bool held() const { return held_; }

 private:
  bool TakeCommand(int64_t now_us);
  void UpdateHold(int64_t now_us, bool release);
  void SendState();
  void SendBoardSample();
  void Record(int64_t now_us, bool received);

  std::unique_ptr<CassieBoardSim> sim_;
  hw_bridge::UdpTransport udp_;
  std::optional<BoardFrameSink> board_;
  EmulatorOptions options_;
  SensorModel sensors_;
  TorqueDelayLine delay_;
  RobotInputGate gate_;
  RadioSchedule radio_;
  hw_bridge::SequenceHeader header_;
  EmulatorTrace trace_;
  EmulatorCounters counters_;

  bool held_ = false;
  bool standing_alone_ = false;  // off the gantry: pelvis height statistics running
  int64_t first_command_us_ = -1;
  int64_t release_us_ = -1;
  double release_pelvis_z_ = 0.0, min_pelvis_z_ = 0.0, max_pelvis_z_ = 0.0;
  uint8_t board_counter_ = 0;

  // Preallocated so that a cycle does not touch the heap.
  std::array<uint8_t, hw_bridge::kCommandDatagramSize> rx_{};
  std::array<uint8_t, hw_bridge::kRobotDatagramSize> tx_{};
  hw_bridge::CassieUserIn command_;
  hw_bridge::CassieOut packet_;
  std::array<can_frame, hw_bridge::kBoardFramesPerSample> frames_{};
  std::array<double, kNumMotors> torque_{};
  std::array<double, kNumMotors> torque_limit_{};
  std::array<double, kNumMotors> true_velocity_{};
  csb::robot_output_t sensed_{};
  csb::board_sensors_t board_sensors_{};
  csb::ground_truth_t truth_{};
};

}  // namespace csb::robot_emulator
