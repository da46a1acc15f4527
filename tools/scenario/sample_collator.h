// Collates what the stack said about one simulated sample: its ground truth, the robot and board estimates made
// from it, and the motor command and controller debug that answer it, all of which carry the sample's seq
// (ground_truth_t, robot_state_t, board_state_t, motor_command_t, controller_debug_t: sample_seq). The scenario
// report judges a sample's estimate and command against that sample's truth, not against whatever has arrived by
// then: in lockstep sim_bridge runs up to the torque delay ahead of its answers, and over one socket per channel
// the channels arrive in an order of LCM's choosing, so "the latest estimate" is another sample in each run.
//
// Samples are released in seq order, each once all of it has come. A part that never comes (a lost message) is
// given up once its own channel has gone kHoldSamples past it (each channel keeps its order, also over one socket
// per channel, where the channels are read in an order of LCM's choosing and a starved reader's truth may run
// seconds ahead of its answers); a sample whose parts keep not coming is released when the ring is full
// (kCapacity samples behind the newest), or at Flush. Its missing part is null and counted, never another
// sample's. A sample answered with damping has no debug to wait for (the controller solves nothing then).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <csb/board_state_t.hpp>
#include <csb/controller_debug_t.hpp>
#include <csb/ground_truth_t.hpp>
#include <csb/motor_command_t.hpp>
#include <csb/robot_state_t.hpp>

namespace csb::scenario {

// One released sample. The pointers are valid only during the release callback.
struct CollatedSample {
  const ground_truth_t* truth = nullptr;           // never null
  const robot_state_t* robot_estimate = nullptr;   // null: never came
  const board_state_t* board_estimate = nullptr;   // null: never came
  const motor_command_t* command = nullptr;        // null: never came
  const controller_debug_t* debug = nullptr;       // null: never came, or the command was damping (no QP solved)
};

// What the collation could not pair, for metrics.json. Each is 0 in a lockstep run that lost nothing.
struct CollationCounts {
  int64_t samples = 0;  // released with their truth
  int64_t without_robot_estimate = 0, without_board_estimate = 0, without_command = 0;
  int64_t without_debug = 0;          // no debug although the command was a torque command (or never came)
  int64_t damping_answers = 0;        // samples answered with damping: no debug expected
  int64_t repeated_messages = 0;      // a second message of one kind for one sample (a resend): the first kept
  int64_t late_messages = 0;          // came after their sample was released: dropped
  int64_t without_truth = 0;          // samples some part came for, but never their truth: dropped
  int64_t messages_without_sample = 0;  // sample_seq < 0 (e.g. the controller's stale-state damping)
};

class SampleCollator {
 public:
  // 2 s of 2 kHz samples (about 10 MB): how far the truth may run ahead of a sample's answers in the runner's
  // delivery before that sample is released without them.
  static constexpr int kCapacity = 4096;
  // 100 ms of samples: how far a channel may go past a sample's message before that message counts as lost. Far
  // beyond lockstep's 6 samples ahead, so a resent answer (which comes after the later samples' answers) is taken.
  static constexpr int64_t kHoldSamples = 200;
  using Release = std::function<void(const CollatedSample&)>;

  explicit SampleCollator(Release release);
  void OnTruth(const ground_truth_t& t);
  void OnRobotEstimate(const robot_state_t& r);
  void OnBoardEstimate(const board_state_t& b);
  void OnCommand(const motor_command_t& c);
  void OnDebug(const controller_debug_t& d);
  // Releases every sample still held (the end of the run), complete or not.
  void Flush();
  const CollationCounts& counts() const { return counts_; }

 private:
  enum Part { kTruth, kRobot, kBoard, kCommand, kDebug, kNumParts };
  struct Slot {
    int64_t seq = -1;
    bool have[kNumParts] = {};
    ground_truth_t truth;
    robot_state_t robot;
    board_state_t board;
    motor_command_t command;
    controller_debug_t debug;
  };

  // The slot to store a part of sample seq in, after making room for it in the ring; null when the part is not
  // stored (late, no sample, already there), each counted.
  Slot* SlotFor(int64_t seq, Part part);
  template <typename T>
  void Store(int64_t seq, Part part, T Slot::*member, const T& message);
  void Saw(int64_t seq, Part part);
  void ReleaseThrough(int64_t last);
  void ReleaseDue(bool flush);
  void ReleaseSlot(Slot& s);
  // Whether sample seq (its slot s, when held) is whole or every part it still lacks has been passed by its channel.
  bool Due(int64_t seq, const Slot* s) const;
  bool Passed(Part part, int64_t seq) const { return newest_[part] - seq >= kHoldSamples; }
  Slot& SlotOf(int64_t seq) { return slots_[static_cast<size_t>(seq % kCapacity)]; }

  Release release_;
  std::vector<Slot> slots_;
  int64_t next_ = 0;                  // the oldest sample not yet released
  int64_t newest_any_ = -1;           // the newest seq any message carried
  int64_t newest_[kNumParts] = {-1, -1, -1, -1, -1};  // the newest seq of each part's channel
  CollationCounts counts_;
};

}  // namespace csb::scenario
