// Distribution of a loop's latencies (sample published -> its command received), kept in fixed bins so that
// recording one on every 2 kHz tick does not allocate: 1 us bins up to 2 ms, then 50 us bins up to 50 ms, and
// one bin above. Percentiles are read at a bin's upper edge (1 us resolution where the loop should be), the
// maximum exactly.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace csb {

class LatencyHistogram {
 public:
  static constexpr int kFineBins = 2000;       // [k, k + 1) us for k < 2000
  static constexpr int64_t kFineWidthUs = 1;
  static constexpr int kCoarseBins = 960;      // [2000 + 50 k, 2000 + 50 (k + 1)) us up to 50 ms
  static constexpr int64_t kCoarseWidthUs = 50;
  static constexpr int kBins = kFineBins + kCoarseBins + 1;  // the last: 50 ms and more

  void Record(int64_t latency_us);
  void Clear();

  int64_t count() const { return count_; }
  int64_t max_us() const { return max_us_; }
  // The latency below which `fraction` (0..1] of the samples lie, in us (the upper edge of its bin; the maximum
  // for the last bin). -1 when nothing was recorded.
  int64_t Percentile(double fraction) const;

  // Bin edges and counts.
  static int64_t BinLowUs(int bin);
  static int64_t BinHighUs(int bin);  // the last bin's is its lower edge: open-ended
  int64_t BinCount(int bin) const { return bins_[bin]; }

  // The non-empty bins as CSV ("low_us,high_us,count"), for the report's histogram. False if it cannot write.
  bool WriteCsv(const std::string& path) const;

 private:
  static int BinOf(int64_t latency_us);

  std::array<int64_t, kBins> bins_{};
  int64_t count_ = 0, max_us_ = -1;
};

}  // namespace csb
