#include "mission_player.h"

namespace csb::scenario {

MissionPlayer::MissionPlayer(const ScenarioSpec& spec, int64_t time_origin_us)
    : spec_(spec), origin_us_(time_origin_us) {}

operator_command_t MissionPlayer::CommandAt(double t) const {
  operator_command_t c = OperatorCommandAt(spec_, t, board_);
  if (over()) {
    operator_command_t stand{};
    stand.utime = c.utime;
    stand.mode = operator_command_t::MODE_STAND;
    stand.num_path_points = 0;
    return stand;
  }
  return c;
}

bool MissionPlayer::OnBoard(const board_state_t& board, operator_command_t* command) {
  if (origin_us_ < 0) origin_us_ = board.utime;
  board_ = board;
  time_s_ = (board.utime - origin_us_) * 1e-6;
  if (!over() && time_s_ >= spec_.duration_s) over_reason_ = "the spec's duration has passed";
  const int64_t slot = (board.utime - origin_us_) / kPeriodUs;
  if (slot == last_slot_) return false;
  last_slot_ = slot;
  *command = CommandAt(time_s_);
  // The controller judges a command's age by the state's message time and takes it at the time it carries: the
  // board's, a lead ahead, so that it is there before that sample is ticked (in lockstep, whatever the load: the
  // sample's time, not this message's arrival, decides when it takes effect).
  command->utime = board.utime + kLeadUs;
  return true;
}

void MissionPlayer::OnStatus(const process_status_t& status) {
  if (status.state == process_status_t::STATE_FAULT && !over())
    over_reason_ = status.process + " reports a fault: " + status.detail;
}

void MissionPlayer::Stop(const std::string& why) {
  if (!over()) over_reason_ = why;
}

}  // namespace csb::scenario
