#include "lockstep_answers.h"

#include "fault_proxy.h"

namespace csb::fault_proxy {

motor_command_t LockstepAnswers::Held(int64_t seq, int64_t utime) const {
  if (have_answer_) return HeldCommand(last_answer_, last_answer_arrival_utime_, utime, seq);
  motor_command_t zero{};  // before the first answer the robot has no input: zero torque
  zero.utime = utime;
  zero.sample_seq = seq;
  zero.command_seq = -1;
  zero.mode = motor_command_t::MODE_ZERO;
  return zero;
}

std::optional<motor_command_t> LockstepAnswers::OnSample(int64_t seq, int64_t utime, int64_t newest_released_seq) {
  if (newest_released_seq > last_controller_seq_) {
    awaited_state_seq_ = newest_released_seq;
    awaited_sample_seq_ = seq;
    awaited_utime_ = utime;
    return std::nullopt;
  }
  awaited_state_seq_ = -1;
  return Sent(Held(seq, utime));
}

std::optional<motor_command_t> LockstepAnswers::OnResend(int64_t seq) {
  if (awaited_state_seq_ >= 0 && awaited_sample_seq_ == seq) {
    awaited_state_seq_ = -1;
    return Sent(Held(seq, awaited_utime_));
  }
  if (have_sent_ && last_sent_.sample_seq == seq) return last_sent_;
  return std::nullopt;
}

motor_command_t LockstepAnswers::Sent(const motor_command_t& answer) {
  last_sent_ = answer;
  have_sent_ = true;
  return answer;
}

std::optional<motor_command_t> LockstepAnswers::OnCommand(const motor_command_t& command) {
  // Answers of this proxy's own, and the controller's repeats of a sample it answered (damping while stale).
  if (command.command_seq < 0 || command.sample_seq <= last_controller_seq_) return std::nullopt;
  last_controller_seq_ = command.sample_seq;
  if (awaited_state_seq_ < 0 || command.sample_seq < awaited_state_seq_) return std::nullopt;
  motor_command_t answer = command;
  answer.sample_seq = awaited_sample_seq_;
  // Its utime stays the time of the state it was computed from (the simulator measures the state's age by it);
  // the robot's input timeout counts from when it received it, the awaited sample's time.
  answer.command_seq = -1;
  last_answer_ = answer;
  last_answer_arrival_utime_ = awaited_utime_;
  have_answer_ = true;
  awaited_state_seq_ = -1;
  return Sent(answer);
}

}  // namespace csb::fault_proxy
