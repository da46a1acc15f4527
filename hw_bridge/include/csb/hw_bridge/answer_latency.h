// How long the stack takes to answer a robot sample: from publishing the sample's robot_output_t to receiving the
// motor command that names it (sample_seq), the figure a robot's users ask for first. Microsecond bins up to
// kMaxTrackedUs, preallocated: recording on every sample does not allocate; the percentiles are read at the status
// rate. Samples answered later than kMaxTrackedUs are counted in the top bin (max still exact).
#pragma once

#include <cstdint>
#include <vector>

namespace csb::hw_bridge {

struct LatencySummary {
  uint64_t count = 0;  // samples answered
  int64_t p50_us = -1, p90_us = -1, p99_us = -1, max_us = -1;  // -1 while nothing was answered
};

class AnswerLatency {
 public:
  static constexpr int64_t kMaxTrackedUs = 20000;

  AnswerLatency() : bins_(kMaxTrackedUs + 1, 0) {}

  // A sample published at published_us was answered at answered_us (the same monotonic clock).
  void Record(int64_t published_us, int64_t answered_us);

  LatencySummary Summary() const;

 private:
  int64_t Percentile(double fraction) const;

  std::vector<uint64_t> bins_;
  uint64_t count_ = 0;
  int64_t max_us_ = -1;
};

}  // namespace csb::hw_bridge
