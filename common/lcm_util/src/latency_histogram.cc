#include "csb/lcm_util/latency_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace csb {

int LatencyHistogram::BinOf(int64_t latency_us) {
  if (latency_us < 0) latency_us = 0;  // a clock read out of order on another core: counted as immediate
  if (latency_us < kFineBins * kFineWidthUs) return static_cast<int>(latency_us / kFineWidthUs);
  const int64_t coarse = (latency_us - kFineBins * kFineWidthUs) / kCoarseWidthUs;
  return coarse < kCoarseBins ? kFineBins + static_cast<int>(coarse) : kBins - 1;
}

int64_t LatencyHistogram::BinLowUs(int bin) {
  if (bin < kFineBins) return bin * kFineWidthUs;
  return kFineBins * kFineWidthUs + (bin - kFineBins) * kCoarseWidthUs;
}

int64_t LatencyHistogram::BinHighUs(int bin) { return bin == kBins - 1 ? BinLowUs(bin) : BinLowUs(bin + 1); }

void LatencyHistogram::Record(int64_t latency_us) {
  ++bins_[BinOf(latency_us)];
  ++count_;
  max_us_ = std::max(max_us_, latency_us);
}

void LatencyHistogram::Clear() {
  bins_.fill(0);
  count_ = 0;
  max_us_ = -1;
}

int64_t LatencyHistogram::Percentile(double fraction) const {
  if (count_ == 0) return -1;
  const int64_t rank = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(fraction * static_cast<double>(count_))));
  int64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen >= rank) return std::min(b == kBins - 1 ? max_us_ : BinHighUs(b), max_us_);
  }
  return max_us_;
}

bool LatencyHistogram::WriteCsv(const std::string& path) const {
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "low_us,high_us,count\n");
  for (int b = 0; b < kBins; ++b)
    if (bins_[b] > 0)
      std::fprintf(f, "%lld,%lld,%lld\n", static_cast<long long>(BinLowUs(b)),
                   static_cast<long long>(b == kBins - 1 ? max_us_ + 1 : BinHighUs(b)),
                   static_cast<long long>(bins_[b]));
  return std::fclose(f) == 0;
}

}  // namespace csb
