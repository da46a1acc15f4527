// The clock of a stream of samples (the estimator's BOARD_STATE, the robot's output) as a process that stamps
// commands for it sees it: the newest sample's own time, moved on by the monotonic time since it came.
//
// The controller judges an operator command's age on the estimator's clock (lockstep simulated time, or the
// robot's), so there is no time to stamp a command with before the first sample: the publisher's own monotonic
// clock would be another clock, and the controller refuses such a command as from the future or as stale. Now()
// says so (nullopt): the operator and the teleop publish nothing until then; the launcher's damping on Ctrl-C goes
// out on its own clock regardless.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>

namespace csb {

class SampleClock {
 public:
  // A sample stamped `sample_utime` (its own clock) came at `arrival_us` (the monotonic clock).
  void OnSample(int64_t sample_utime, int64_t arrival_us) {
    sample_utime_ = sample_utime;
    arrival_us_ = arrival_us;
  }
  // The samples' clock at monotonic `now_us`; never behind the newest sample, nothing before the first.
  std::optional<int64_t> Now(int64_t now_us) const {
    if (!arrival_us_) return std::nullopt;
    return sample_utime_ + std::max<int64_t>(0, now_us - *arrival_us_);
  }
  // When the newest sample came (monotonic); nothing before the first.
  std::optional<int64_t> arrival_us() const { return arrival_us_; }

 private:
  int64_t sample_utime_ = 0;
  std::optional<int64_t> arrival_us_;
};

}  // namespace csb
