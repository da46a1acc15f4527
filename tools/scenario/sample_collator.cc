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

// Whatever the message made due is released once it is stored: its own sample, or earlier ones whose missing
// part its channel has now passed (also when the message itself is not stored).
template <typename T>
void SampleCollator::Store(int64_t seq, Part part, T Slot::*member, const T& message) {
  if (Slot* slot = SlotFor(seq, part)) {
    slot->*member = message;
    slot->have[part] = true;
  }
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
  Saw(seq, part);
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

// Sample seq has come on this part's channel. Beyond the ring, the oldest samples are released to make room; a seq
// far beyond everything held (the count restarted, or a stream that did not start at 0) releases everything held
// first and starts there, instead of stepping through the gap.
void SampleCollator::Saw(int64_t seq, Part part) {
  if (seq >= next_ + kCapacity) {
    if (seq > newest_any_ + kCapacity) {
      Flush();
      next_ = seq;
    } else {
      ReleaseThrough(seq - kCapacity);
    }
  }
  newest_any_ = std::max(newest_any_, seq);
  newest_[part] = std::max(newest_[part], seq);
}

void SampleCollator::Flush() { ReleaseDue(true); }

void SampleCollator::ReleaseThrough(int64_t last) {
  for (; next_ <= last; ++next_) {
    Slot& s = SlotOf(next_);
    if (s.seq == next_) ReleaseSlot(s);
  }
}

void SampleCollator::ReleaseDue(bool flush) {
  for (; next_ <= newest_any_; ++next_) {
    Slot& s = SlotOf(next_);
    const bool held = s.seq == next_;
    if (!flush && !Due(next_, held ? &s : nullptr)) return;
    if (held) ReleaseSlot(s);
  }
}

bool SampleCollator::Due(int64_t seq, const Slot* s) const {
  const bool has_command = s && s->have[kCommand];
  const bool debug_expected = !has_command || s->command.mode == motor_command_t::MODE_TORQUE;
  for (int p = 0; p < kNumParts; ++p) {
    const Part part = static_cast<Part>(p);
    const bool lacking = !(s && s->have[part]) && (part != kDebug || debug_expected);
    if (lacking && !Passed(part, seq)) return false;
  }
  return true;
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
