// The controller process's loop: LCM in (robot state, board state, operator command), the balance law, LCM out
// (motor command on every new state, debug, heartbeat). Knows nothing of where the state comes from: the same
// binary runs against sim_bridge or hw_bridge.
#pragma once

#include <csignal>

#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <csb/board_state_t.hpp>
#include <csb/controller_debug_t.hpp>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/message_publisher.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/motor_command_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/robot_state_t.hpp>

#include "csb/controller/balance_controller.h"
#include "csb/controller/controller_config.h"
#include "csb/controller/held_operator_commands.h"
#include "csb/controller/lcm_adapters.h"
#include "csb/controller/operator_command_gate.h"
#include "csb/controller/ride_planner.h"
#include "csb/controller/safety_monitor.h"
#include "csb/controller/sample_pairing.h"
#include "csb/controller/state_predictor.h"

namespace csb::controller {

// Timing of the node's loop, beside the configuration's safety settings.
struct NodeTiming {
  int64_t board_wait_us = 1000;      // a robot state waits this long at most for its sample's board state
  int64_t stale_damping_period_us = 500;  // damping commands while the state is stale: the robot's 2 kHz
};

class ControllerNode {
 public:
  // state_channel_prefix is put before the robot and board state channel names (a fault-injection proxy in
  // between republishes them so); empty in normal use.
  ControllerNode(lcm::LCM* lcm, const ControllerConfig& config, int8_t initial_mode,
                 const std::string& state_channel_prefix = "", const NodeTiming& timing = NodeTiming());
  // Runs until `duration_s` of wall time passed (<= 0: forever), *stop is set (a signal) or LCM fails. Returns
  // the exit code: 0 when stopped or done, after a final status.
  int Run(double duration_s, const volatile std::sig_atomic_t* stop = nullptr);

 private:
  void OnRobotState(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg);
  void OnBoardState(const lcm::ReceiveBuffer*, const std::string&, const board_state_t* msg);
  void OnOperator(const operator_command_t& command);
  // The gate's verdict on an operator command at the current tick's clock; an accepted one takes effect.
  void TakeOperator(const operator_command_t& command);
  // Ticks the waiting robot states, in order, whose board states are there (or known lost); the wall-clock bound
  // of the wait only when clock_may_end_wait (after a drain of what was delivered).
  void TickIfReady(int64_t now_us, bool clock_may_end_wait);
  void TickOldest();
  void Tick(const robot_state_t& state, const board_state_t* board, int64_t received_us);
  // No state for stale_state_ms: damping, at the robot's rate, until states come again.
  void DampWhileStale(int64_t now_us);
  void PublishDamping(int64_t sample_seq, int64_t utime, SafetyVerdict why);
  void SetState(int8_t state, const char* detail);
  // The pelvis rate gain for the predictor's horizon, and the horizon in the status.
  void FollowHorizonWithRateGain();

  lcm::LCM* lcm_;
  ControllerConfig config_;
  cassie_model::CassieModel model_;
  BalanceController balance_;
  SafetyMonitor safety_;
  RidePlanner ride_;
  OperatorCommandGate operator_gate_;
  RideDebug ride_debug_;
  MessagePublisher<motor_command_t> command_pub_;
  MessagePublisher<controller_debug_t> debug_pub_;
  StatusPublisher status_;
  CheckedSubscription<operator_command_t> operator_sub_;
  int c_ticks_ = 0, c_damping_ = 0, c_qp_fallback_ = 0, c_qp_failed_ = 0, c_tick_overruns_ = 0, c_max_tick_us_ = 0;
  // Operator commands refused: in total, and by reason.
  int c_bad_operator_ = 0, c_undecodable_operator_ = 0, c_invalid_operator_ = 0, c_stale_operator_ = 0,
      c_reordered_operator_ = 0;
  int c_operator_expired_ = 0;  // times the last command taken outlived the timeout
  int c_paired_ = 0, c_unpaired_ = 0, c_stale_damping_ = 0, c_repeated_states_ = 0, c_answers_resent_ = 0;
  int c_operator_on_arrival_ = 0, c_operator_dropped_ = 0;  // operator commands taken when they came; dropped unheld
  // The prediction horizon in use; ticks without a measured delay.
  int c_horizon_us_ = 0, c_configured_delay_ticks_ = 0;

  int8_t mode_ = 0;
  NodeTiming timing_;
  SamplePairing pairing_;
  StatePredictor predictor_;  // the state carried over the delay before the solve
  int64_t last_stale_damping_us_ = -1;
  HeldOperatorCommands held_operator_;  // operator commands waiting for their time
  bool operator_expired_ = false;
  BalanceState state_;
  BoardState board_;
  RideCommand ride_command_;
  BalanceReference ref_;
  BalanceOutput out_;
  motor_command_t command_{};
  motor_command_t answer_{};  // the last tick's command, sent again when its sample comes again
  controller_debug_t debug_{};
  int64_t command_seq_ = 0;
  int64_t last_sample_seq_ = -1, last_utime_ = 0;
};

}  // namespace csb::controller
