#include "csb/controller/sample_pairing.h"

namespace csb::controller {

void SamplePairing::OnRobotState(const robot_state_t& state, int64_t now_us) {
  if (waiting_) ++unpaired_;  // not taken before the next one: replaced, its tick skipped
  robot_ = state;
  robot_arrival_us_ = now_us;
  waiting_ = true;
}

void SamplePairing::OnBoardState(const board_state_t& state) {
  if (have_board_ && state.sample_seq <= board_.sample_seq) return;  // older or repeated: the newer one stays
  board_ = state;
  have_board_ = board_expected_ = true;
}

bool SamplePairing::Ready(int64_t now_us) const {
  if (!waiting_) return false;
  if (!board_expected_ || (have_board_ && board_.sample_seq >= robot_.sample_seq)) return true;
  return now_us - robot_arrival_us_ >= board_wait_us_;
}

const robot_state_t& SamplePairing::Take(const board_state_t** board) {
  waiting_ = false;
  if (have_board_ && board_.sample_seq == robot_.sample_seq) {
    ++paired_;
  } else {
    ++unpaired_;
    if (!have_board_) board_expected_ = false;  // the wait ran out without any board state: a robot without one
  }
  *board = have_board_ ? &board_ : nullptr;
  return robot_;
}

}  // namespace csb::controller
