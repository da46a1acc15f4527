#include "csb/hw_bridge/answer_latency.h"

#include <algorithm>
#include <cmath>

namespace csb::hw_bridge {

void AnswerLatency::Record(int64_t published_us, int64_t answered_us) {
  const int64_t latency = std::max<int64_t>(0, answered_us - published_us);
  ++bins_[static_cast<size_t>(std::min(latency, kMaxTrackedUs))];
  ++count_;
  max_us_ = std::max(max_us_, latency);
}

// The smallest latency that at least `fraction` of the answered samples did not exceed.
int64_t AnswerLatency::Percentile(double fraction) const {
  const uint64_t rank = std::max<uint64_t>(1, static_cast<uint64_t>(std::ceil(fraction * count_)));
  uint64_t seen = 0;
  for (size_t us = 0; us < bins_.size(); ++us) {
    seen += bins_[us];
    if (seen >= rank) return std::min(static_cast<int64_t>(us), max_us_);
  }
  return max_us_;
}

LatencySummary AnswerLatency::Summary() const {
  LatencySummary s;
  s.count = count_;
  if (count_ == 0) return s;
  s.p50_us = Percentile(0.50);
  s.p90_us = Percentile(0.90);
  s.p99_us = Percentile(0.99);
  s.max_us = max_us_;
  return s;
}

}  // namespace csb::hw_bridge
