// The operator's part of a scenario spec, played against whatever stack is running: the spec's command (speed,
// heading law, path) at 50 Hz of the board state's message time, and a stand when the spec's time is up, when a
// process reports a fault or when the operator stops it. tools/mission and the scenario runner both play specs
// with it. No transport here: the caller feeds it messages and publishes what it returns.
#pragma once

#include <cstdint>
#include <string>

#include <csb/board_state_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process_status_t.hpp>

#include "scenario.h"

namespace csb::scenario {

class MissionPlayer {
 public:
  static constexpr int64_t kPeriodUs = 20000;  // 50 Hz
  // A command computed on the board state at time t is stamped t + kLeadUs: the controller takes it at the first
  // state at or after that time. 100 samples on: in lockstep the runner would have to fall that far behind the
  // simulation for the command to come late (with 20 ms, 1 run in about 16 of a sweep of parallel runs did,
  // operator_commands_taken_on_arrival); for a person's commands 50 ms is no delay.
  static constexpr int64_t kLeadUs = 50000;

  // time_origin_us: message time of the spec's t = 0; < 0: the first board state's time (a stack already running).
  MissionPlayer(const ScenarioSpec& spec, int64_t time_origin_us);

  // The latest board estimate. True when a command is due: *command is the spec's at this time, or a stand once
  // the mission is over.
  bool OnBoard(const board_state_t& board, operator_command_t* command);
  // A process's heartbeat: a FAULT ends the mission.
  void OnStatus(const process_status_t& status);
  // Ends the mission (Ctrl-C): the next commands are stands.
  void Stop(const std::string& why);

  // The spec's time of the latest board state, s (0 before the first).
  double time() const { return time_s_; }
  bool over() const { return !over_reason_.empty(); }
  const std::string& over_reason() const { return over_reason_; }
  const board_state_t& board() const { return board_; }

  // The command for spec time t: a stand once the mission is over.
  operator_command_t CommandAt(double t) const;

 private:
  const ScenarioSpec& spec_;
  int64_t origin_us_ = 0;
  int64_t last_slot_ = -1;
  double time_s_ = 0;
  board_state_t board_{};
  std::string over_reason_;
};

}  // namespace csb::scenario
