#include "csb/controller/sample_pairing.h"

namespace csb::controller {
namespace {

int SlotOf(int64_t seq) {
  const int64_t m = seq % SamplePairing::kCapacity;
  return static_cast<int>(m < 0 ? m + SamplePairing::kCapacity : m);
}

}  // namespace

bool SamplePairing::OnRobotState(const robot_state_t& state, int64_t now_us) {
  return robots_.push_back(Waiting{state, now_us});
}

void SamplePairing::OnBoardState(const board_state_t& state) {
  const int slot = SlotOf(state.sample_seq);
  // Kept unless a newer one holds the slot already (an older or repeated message changes nothing).
  if (!have_board_[slot] || state.sample_seq > boards_[slot].sample_seq) {
    boards_[slot] = state;
    have_board_[slot] = true;
  }
  if (!have_newest_ || state.sample_seq > newest_board_.sample_seq) newest_board_ = state;
  have_newest_ = board_expected_ = true;
}

const board_state_t* SamplePairing::BoardOf(int64_t seq) const {
  const int slot = SlotOf(seq);
  return have_board_[slot] && boards_[slot].sample_seq == seq ? &boards_[slot] : nullptr;
}

const board_state_t* SamplePairing::NewestBefore(int64_t seq) const {
  const board_state_t* best = nullptr;
  for (int i = 0; i < kCapacity; ++i)
    if (have_board_[i] && boards_[i].sample_seq < seq && (!best || boards_[i].sample_seq > best->sample_seq))
      best = &boards_[i];
  // Older than every one kept: the newest there is (an old message, or a restarted count).
  if (!best && have_newest_) best = &newest_board_;
  return best;
}

bool SamplePairing::Ready(int64_t now_us, bool clock_may_end_wait) const {
  if (robots_.empty()) return false;
  const Waiting& w = robots_.front();
  if (robots_.full() || !board_expected_ || BoardOf(w.state.sample_seq)) return true;
  if (have_newest_ && newest_board_.sample_seq > w.state.sample_seq) return true;
  return clock_may_end_wait && now_us - w.arrival_us >= board_wait_us_;
}

bool SamplePairing::Queued(int64_t seq) const {
  for (int i = 0; i < robots_.size(); ++i)
    if (robots_.at(i).state.sample_seq == seq) return true;
  return false;
}

const robot_state_t& SamplePairing::Take(const board_state_t** board) {
  taken_ = robots_.front().state;
  taken_arrival_us_ = robots_.front().arrival_us;
  robots_.pop_front();
  const board_state_t* same = BoardOf(taken_.sample_seq);
  if (same) {
    ++paired_;
    *board = same;
  } else {
    ++unpaired_;
    if (!have_newest_) board_expected_ = false;  // the wait ran out without any board state: a robot without one
    *board = NewestBefore(taken_.sample_seq);
  }
  return taken_;
}

}  // namespace csb::controller
