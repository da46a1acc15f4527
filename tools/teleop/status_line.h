// The teleop's live status line: what it asks for (mode, speed, turn, lean), what the board does (speed, heading,
// from the estimator), and each process's heartbeat state (controller, estimator, the bridge), with the faults:
// a process in FAULT or DIVERGED, or silent for longer than a second.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <csb/board_state_t.hpp>
#include <csb/process_status_t.hpp>

#include "teleop_keys.h"

namespace csb::teleop {

class StatusBoard {
 public:
  void OnStatus(const process_status_t& status, int64_t now_us);
  void OnBoard(const board_state_t& board) { board_ = board; }

  std::string Line(const TeleopState& teleop, int64_t now_us) const;

 private:
  struct Heard {
    int8_t state = 0;
    std::string detail;
    int64_t at_us = 0;
  };
  std::string Process(const char* label, const std::string& name, int64_t now_us, std::string* faults) const;
  std::map<std::string, Heard> heard_;
  std::optional<board_state_t> board_;
};

const char* ModeName(int8_t mode);
const char* StateName(int8_t state);

}  // namespace csb::teleop
