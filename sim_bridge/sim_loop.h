// The sim_bridge loops: lockstep (one step per received command, deterministic) and real time (2 kHz wall clock,
// the robot's behaviour: the last command is held, torques go to zero 10 ms after it).
#pragma once

#include <csignal>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <csb/board_sensors_t.hpp>
#include <csb/cassie_robot_input.h>
#include <csb/ground_truth_t.hpp>
#include <csb/lcm_util/latency_histogram.h>
#include <csb/lcm_util/message_publisher.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/motor_command_t.hpp>
#include <csb/robot_output_t.hpp>
#include <csb/transport_delay_window.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "sensor_model.h"
#include "state_snapshot.h"

namespace csb {

struct PelvisPush {
  double start_s = -1.0;  // < 0: no push
  double duration_s = 0.0;
  double force[3] = {0, 0, 0};  // N, world (a torque push: N m, world)
  bool Active(double t) const { return start_s >= 0 && t >= start_s && t < start_s + duration_s; }
};

// A patch of lower friction as a time window: the foot-pad contacts' friction is `mu` from start for duration s,
// the scene's (or the variation's) before and after.
struct FrictionWindow {
  double start_s = -1.0;  // < 0: none
  double duration_s = 0.0;
  double mu = 1.0;
};

struct SimLoopOptions {
  bool lockstep = true;
  double duration_s = 10.0;
  uint64_t seed = 1;
  SensorNoiseConfig noise;
  SensorBias sensor_bias;      // one robot's constant sensor errors (a model variation), with or without noise
  int extra_delay_steps = 0;   // a transport delay the controller does not know, added to the torque delay
  PelvisPush push;
  PelvisPush torque_push;      // a torque on the pelvis (a yaw push)
  FrictionWindow friction_window;
  double pad_friction = 1.0;   // the pads' friction outside the window (restored after it)
  // Lockstep: how many samples may be simulated ahead of the oldest one not answered yet. An answer acts on the
  // joints only after the torque delay, so up to that many steps can be taken before it is needed without changing
  // a single torque: MuJoCo steps on one core while the estimator and the controller work on the other. -1: the
  // torque delay (the most that leaves the run unchanged); 0: one step per answer.
  int lockstep_ahead = -1;
  int lockstep_resend_ms = 200;      // republish the current sample when no answer came in this long
  double lockstep_give_up_s = 10.0;  // exit with an error when no command at all arrives for this long
  int64_t realtime_command_timeout_us = kRobotInputTimeoutUs;  // robot behaviour: zero torque after the last command
  std::string latency_histogram_path;  // where the sample-to-command latency histogram goes (CSV); empty: nowhere
  StateSnapshot* viewer_snapshot = nullptr;  // when set, offered the state after each step (sim_bridge --viewer)
};

// The board's sensor node samples at 1 kHz: one board sample every second robot sample (those with even seq).
inline constexpr int kRobotSamplesPerBoardSample = 2;

class SimLoop {
 public:
  SimLoop(lcm::LCM* lcm, std::unique_ptr<CassieBoardSim> sim, const SimLoopOptions& options);
  // Returns the process exit code: 0 on a completed run, or one stopped early by *stop (a signal).
  int Run(const volatile std::sig_atomic_t* stop = nullptr);

 private:
  void OnCommand(const lcm::ReceiveBuffer*, const std::string&, const motor_command_t* msg);
  void PublishSample();
  void ApplyCommandAndStep();
  // Lockstep: the answer to a sample in flight (the first one counts), and whether the next step may be taken.
  void TakeLockstepAnswer(const motor_command_t& msg);
  // Records the answer to sample seq and moves the oldest unanswered sample on past every answered one.
  void SetAnswer(int64_t seq, const motor_command_t& command);
  bool LockstepStepAllowed() const;
  // Lockstep, no answer for a while: the current sample again (exactly as first sent), or, when a later sample has
  // been answered, the oldest one's answer is lost and it gets its predecessor's, as the robot holds a command.
  void RecoverLockstep();
  std::array<double, kNumMotors> TorqueOf(const motor_command_t& command, const double* motor_velocity) const;
  int RunLockstep();
  int RunRealtime();
  // Until the absolute CLOCK_MONOTONIC time `until`, handles LCM messages as they arrive, so that a command's time
  // is taken when it comes rather than at the next step (the robot's 10 ms input timeout counts from it). -1 on an
  // LCM error.
  int SleepHandlingMessages(const timespec& until);
  void PublishStatus(bool force);
  // Sample-to-command latency: wall time from publishing sample `seq` to receiving its first command.
  void NotePublished(int64_t seq, int64_t wall_us);
  void NoteAnswered(int64_t seq, int64_t wall_us);

  lcm::LCM* lcm_;
  const volatile std::sig_atomic_t* stop_ = nullptr;  // set by Run: the process's stop flag (a signal)
  std::unique_ptr<CassieBoardSim> sim_;
  SimLoopOptions options_;
  SensorModel sensors_;
  TorqueDelayLine delay_;
  MessagePublisher<robot_output_t> output_pub_;
  MessagePublisher<board_sensors_t> board_pub_;
  MessagePublisher<ground_truth_t> truth_pub_;
  StatusPublisher status_;
  int c_steps_ = 0, c_commands_ = 0, c_dropped_ = 0, c_stale_ = 0, c_resends_ = 0, c_overruns_ = 0, c_late_ = 0,
      c_timeouts_ = 0, c_warnings_ = 0;
  int c_binding_releases_ = 0;
  int c_repeated_ = 0, c_lost_answers_ = 0, c_latency_samples_ = 0, c_latency_p50_ = 0, c_latency_p90_ = 0,
      c_latency_p99_ = 0, c_latency_max_ = 0;
  int c_transport_delay_ = 0;

  // Lockstep: the samples in flight by seq modulo kInFlightSlots: what was published (a resend is the same
  // bytes, not new sensor noise) and the answer taken for it (damping acts on the velocities of its own sample).
  struct InFlightSample {
    int64_t seq = -1;
    bool answered = false;
    bool has_board = false;
    motor_command_t command{};
    robot_output_t output{};
    board_sensors_t board{};
    ground_truth_t truth{};
  };
  static constexpr int kInFlightSlots = 2 * TorqueDelayLine::kMaxDelay + 2;
  InFlightSample& Slot(int64_t seq) { return in_flight_[static_cast<size_t>(seq % kInFlightSlots)]; }
  void PublishInFlight(const InFlightSample& s);
  int torque_delay_steps_ = 0;
  int lockstep_ahead_ = 0;
  int64_t oldest_unanswered_ = 0;    // lockstep: every sample before it has its answer
  int64_t newest_answered_ = -1;
  int64_t lockstep_total_steps_ = 0;
  std::vector<InFlightSample> in_flight_;

  robot_output_t output_{};
  board_sensors_t board_{};
  ground_truth_t truth_{};
  int64_t seq_ = 0;
  motor_command_t command_{};
  bool have_command_ = false;
  int64_t last_command_wall_us_ = -1;
  // The publishing times of the last samples (a real-time answer may come a few periods late), by seq modulo.
  static constexpr int kLatencySlots = 64;
  std::array<int64_t, kLatencySlots> published_seq_{}, published_wall_us_{};
  std::array<bool, kLatencySlots> answered_{};
  LatencyHistogram latency_;
  // The controller's transport delay, carried on every robot output: lockstep, the age in simulated time of the
  // state behind the command acting at each step; real time, the wall-clock latency of each answered sample.
  TransportDelayWindow transport_delay_;
  int64_t last_status_us_ = -1;
  bool in_friction_window_ = false;
};

}  // namespace csb
