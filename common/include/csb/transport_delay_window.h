// The transport delay a bridge measures for the controller's delay compensation: the mean of the last
// kWindowSamples measurements (about 0.5 s at the robot's 2 kHz), each the age of the state behind a command, in
// microseconds. A mean, not a median: with jitter the age takes a few discrete values (whole samples in lockstep)
// and the prediction wants their average; each measurement is clamped to kMaxDelayUs first so that one stall cannot
// swing it. The window is a fixed ring with a running integer sum: recording and reading on every 2 kHz tick
// allocate nothing and give the same figure on every machine for the same inputs. Measurements are placed by the
// bridge's sample number; one kStaleSamples older than the sample asking is stale, and a window with nothing recent
// in it has no measurement (the controller then falls back to its configured delay).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace csb {

class TransportDelayWindow {
 public:
  static constexpr int kWindowSamples = 1024;     // 0.512 s at 2 kHz
  static constexpr int64_t kMaxDelayUs = 50000;   // the controller's limit of a useful prediction
  static constexpr int64_t kStaleSamples = 200;   // 100 ms at 2 kHz without a measurement: none

  // A measured delay (us; negative counts as 0) at bridge sample `sample`.
  void Record(int64_t delay_us, int64_t sample) {
    const int32_t clamped = static_cast<int32_t>(std::clamp<int64_t>(delay_us, 0, kMaxDelayUs));
    if (count_ == kWindowSamples) sum_ -= ring_[static_cast<size_t>(next_)];
    else ++count_;
    ring_[static_cast<size_t>(next_)] = clamped;
    sum_ += clamped;
    next_ = (next_ + 1) % kWindowSamples;
    last_sample_ = sample;
  }

  // Whether there is a measurement recent enough at bridge sample `sample`.
  bool Measured(int64_t sample) const {
    return count_ > 0 && sample - last_sample_ <= kStaleSamples && sample >= last_sample_ - kStaleSamples;
  }

  // The mean over the window, rounded to the microsecond; -1 when not Measured(sample).
  int32_t MeanUs(int64_t sample) const {
    if (!Measured(sample)) return -1;
    return static_cast<int32_t>((sum_ + count_ / 2) / count_);
  }

  int count() const { return count_; }

 private:
  std::array<int32_t, kWindowSamples> ring_{};
  int64_t sum_ = 0;
  int count_ = 0;
  int next_ = 0;
  int64_t last_sample_ = 0;
};

}  // namespace csb
