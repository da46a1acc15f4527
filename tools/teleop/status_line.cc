#include "status_line.h"

#include <cmath>
#include <cstdio>

namespace csb::teleop {
namespace {

constexpr int64_t kSilentUs = 1000000;

}  // namespace

const char* ModeName(int8_t mode) {
  switch (mode) {
    case operator_command_t::MODE_DAMPING: return "DAMPING";
    case operator_command_t::MODE_STAND: return "STAND";
    case operator_command_t::MODE_RIDE: return "RIDE";
    default: return "IDLE";
  }
}

const char* StateName(int8_t state) {
  switch (state) {
    case process_status_t::STATE_OK: return "ok";
    case process_status_t::STATE_STALE_INPUT: return "stale";
    case process_status_t::STATE_DIVERGED: return "DIVERGED";
    case process_status_t::STATE_DAMPING: return "damping";
    case process_status_t::STATE_FAULT: return "FAULT";
    default: return "?";
  }
}

void StatusBoard::OnStatus(const process_status_t& status, int64_t now_us) {
  Heard& h = heard_[status.process];
  h.state = status.state;
  h.detail = status.detail;
  h.at_us = now_us;
}

std::string StatusBoard::Process(const char* label, const std::string& name, int64_t now_us,
                                 std::string* faults) const {
  const auto it = heard_.find(name);
  if (it == heard_.end()) return std::string(label) + " -";
  const Heard& h = it->second;
  if (now_us - h.at_us > kSilentUs) {
    *faults += (faults->empty() ? "" : ", ") + name + " silent";
    return std::string(label) + " SILENT";
  }
  if (h.state == process_status_t::STATE_FAULT || h.state == process_status_t::STATE_DIVERGED)
    *faults += (faults->empty() ? "" : ", ") + name + ": " + h.detail;
  return std::string(label) + " " + StateName(h.state) + " (" + h.detail + ")";
}

std::string StatusBoard::Line(const TeleopState& teleop, int64_t now_us) const {
  char head[160];
  std::snprintf(head, sizeof head, "%s %.2f m/s turn %+.2f rad/s lean %s", ModeName(teleop.mode()), teleop.speed(),
                teleop.heading_rate(), teleop.lean() ? "on" : "off");
  char board[96] = "board -";
  if (board_) {
    std::snprintf(board, sizeof board, "board %.2f m/s heading %.1f deg", board_->speed,
                  board_->theta * 180.0 / M_PI);
  }
  std::string faults;
  const bool sim = heard_.count("sim_bridge") > 0;
  std::string line = std::string(head) + " | " + board + " | " + Process("controller", "controller", now_us, &faults) +
                     " | " + Process("estimator", "estimator", now_us, &faults) + " | " +
                     Process(sim ? "sim_bridge" : "hw_bridge", sim ? "sim_bridge" : "hw_bridge", now_us, &faults);
  return line + " | faults: " + (faults.empty() ? "none" : faults);
}

}  // namespace csb::teleop
