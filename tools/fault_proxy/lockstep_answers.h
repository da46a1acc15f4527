// The robot's side of a delayed link for a lockstep simulator. sim_bridge in lockstep steps only once a command
// answers the sample it published; a state delayed by the proxy reaches the controller some samples later, and
// the controller's answer names that older sample, which the simulator does not take. LockstepAnswers answers
// every sample as a robot behind the delayed link sees it: with the controller's answer to the newest state
// released to it at that sample, or, when no new state was released (the delay, a gap of the jitter, a loss), with
// the last answer held, its torques zero 10 ms after it (the robot's input timeout) and zero before any answer.
// Answers carry command_seq -1, so that they are told apart from the controller's commands, and the utime of the
// controller's command they pass on (the time of the state it was computed from), so that the simulator sees how
// old the state behind each acting command is.
#pragma once

#include <cstdint>
#include <optional>

#include <csb/motor_command_t.hpp>

namespace csb::fault_proxy {

class LockstepAnswers {
 public:
  // Sample seq at message time utime arrived; newest_released_seq is the newest robot state handed to the
  // controller at it that is newer than every one before (-1: none). Returns the answer to send now, or nothing
  // when the controller's answer to newest_released_seq is awaited.
  std::optional<motor_command_t> OnSample(int64_t seq, int64_t utime, int64_t newest_released_seq);
  // A command on the command channel. Returns the awaited sample's answer when this is the controller's answer
  // to the state it waits for (or to a newer one).
  std::optional<motor_command_t> OnCommand(const motor_command_t& command);
  // Sample seq again: the simulator resends a sample whose answer it did not get (a message lost on a loaded
  // machine: the state to the controller, its answer, or this proxy's answer). Returns the answer to send again,
  // or, when the controller's answer is still awaited, the held command in its place (the robot's reading of a
  // lost command); nothing for a sample this proxy does not know.
  std::optional<motor_command_t> OnResend(int64_t seq);
  bool awaiting() const { return awaited_state_seq_ >= 0; }

 private:
  motor_command_t Held(int64_t seq, int64_t utime) const;
  motor_command_t Sent(const motor_command_t& answer);

  motor_command_t last_sent_{};     // the last answer of any kind, for a resend
  bool have_sent_ = false;
  motor_command_t last_answer_{};   // the last controller answer relabelled for a sample (never a held one)
  int64_t last_answer_arrival_utime_ = 0;  // message time the robot received it at
  bool have_answer_ = false;
  int64_t last_controller_seq_ = -1;
  int64_t awaited_state_seq_ = -1;  // the released state whose answer is awaited
  int64_t awaited_sample_seq_ = -1;
  int64_t awaited_utime_ = 0;
};

}  // namespace csb::fault_proxy
