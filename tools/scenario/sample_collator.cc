#include "sample_collator.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace csb::scenario {

SampleCollator::SampleCollator(Release release) : release_(std::move(release)), slots_(kCapacity) {}

void SampleCollator::OnTruth(const ground_truth_t& t) { Store(t.sample_seq, kTruth, &Slot::truth, t); }
void SampleCollator::OnRobotEstimate(const robot_state_t& r) { Store(r.sample_seq, kRobot, &Slot::robot, r); }
void SampleCollator::OnBoardEstimate(const board_state_t& b) { Store(b.sample_seq, kBoard, &Slot::board, b); }
void SampleCollator::OnCommand(const motor_command_t& c) { Store(c.sample_seq, kCommand, &Slot::command, c); }
void SampleCollator::OnDebug(const controller_debug_t& d) { Store(d.sample_seq, kDebug, &Slot::debug, d); }

template <typename T>
void SampleCollator::Store(int64_t seq, Part part, T Slot::*member, const T& message) {
  Slot* slot = SlotFor(seq, part);
  if (slot == nullptr) return;
  slot->*member = message;
  slot->have[part] = true;
  ReleaseDue(false);
}

SampleCollator::Slot* SampleCollator::SlotFor(int64_t seq, Part part) {
  if (seq < 0) {
    ++counts_.messages_without_sample;
    return nullptr;
  }
  if (seq < next_) {
    ++counts_.late_messages;
    return nullptr;
  }
  Saw(seq);
  Slot& slot = SlotOf(seq);
  if (slot.seq != seq) {  // a sample released long ago: its buffers are reused (no allocation once warm)
    slot.seq = seq;
    std::fill(std::begin(slot.have), std::end(slot.have), false);
  }
  if (slot.have[part]) {
    ++counts_.repeated_messages;
    return nullptr;
  }
  return &slot;
}

// The stack has reached sample seq: every sample kHoldSamples behind it is due. A seq far beyond the ring (the
// count restarted, or the first message of a stream that did not start at 0) releases everything held first and
// starts there, instead of stepping through the gap.
void SampleCollator::Saw(int64_t seq) {
  if (seq > newest_ + kCapacity - kHoldSamples) {
    Flush();
    next_ = seq;
  }
  newest_ = std::max(newest_, seq);
  ReleaseDue(false);
}

void SampleCollator::Flush() { ReleaseDue(true); }

void SampleCollator::ReleaseDue(bool flush) {
  while (next_ <= newest_) {
    Slot& s = SlotOf(next_);
    const bool held = s.seq == next_;
    const bool overdue = flush || newest_ - next_ >= kHoldSamples;
    if (!overdue && !(held && Complete(s))) return;
    if (held) ReleaseSlot(s);
    ++next_;
  }
}

bool SampleCollator::Complete(const Slot& s) {
  if (!(s.have[kTruth] && s.have[kRobot] && s.have[kBoard] && s.have[kCommand])) return false;
  return s.have[kDebug] || s.command.mode != motor_command_t::MODE_TORQUE;
}

void SampleCollator::ReleaseSlot(Slot& s) {
  if (!s.have[kTruth]) {
    ++counts_.without_truth;
    return;
  }
  ++counts_.samples;
  CollatedSample out;
  out.truth = &s.truth;
  out.robot_estimate = s.have[kRobot] ? &s.robot : nullptr;
  out.board_estimate = s.have[kBoard] ? &s.board : nullptr;
  out.command = s.have[kCommand] ? &s.command : nullptr;
  out.debug = s.have[kDebug] ? &s.debug : nullptr;
  if (!out.robot_estimate) ++counts_.without_robot_estimate;
  if (!out.board_estimate) ++counts_.without_board_estimate;
  if (!out.command) ++counts_.without_command;
  const bool damping = out.command && out.command->mode != motor_command_t::MODE_TORQUE;
  if (damping) ++counts_.damping_answers;
  if (!out.debug && !damping) ++counts_.without_debug;
  release_(out);
}

}  // namespace csb::scenario
