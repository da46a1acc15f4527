// The latency histogram's percentiles against the exact ones of known samples, at its bin resolution.
#include "csb/lcm_util/latency_histogram.h"
#include "temp_path.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace csb {
namespace {

int64_t ExactPercentile(std::vector<int64_t> v, double fraction) {
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::max(1.0, std::ceil(fraction * static_cast<double>(v.size()))));
  return v[rank - 1];
}

TEST(LatencyHistogram, NothingRecordedIsNoPercentileNotZero) {
  LatencyHistogram h;
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.Percentile(0.5), -1);
  EXPECT_EQ(h.max_us(), -1);
}

TEST(LatencyHistogram, PercentilesWithinOneBinOfTheExactOnes) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> latency(std::log(300.0), 0.8);  // a long tail into the coarse bins
  LatencyHistogram h;
  std::vector<int64_t> samples;
  for (int i = 0; i < 100000; ++i) {
    const int64_t us = static_cast<int64_t>(latency(rng));
    samples.push_back(us);
    h.Record(us);
  }
  EXPECT_EQ(h.count(), 100000);
  EXPECT_EQ(h.max_us(), *std::max_element(samples.begin(), samples.end()));
  for (double f : {0.5, 0.9, 0.99, 0.999}) {
    const int64_t exact = ExactPercentile(samples, f);
    const int64_t width = exact < 2000 ? LatencyHistogram::kFineWidthUs : LatencyHistogram::kCoarseWidthUs;
    EXPECT_GE(h.Percentile(f), exact) << f;  // the bin's upper edge
    EXPECT_LE(h.Percentile(f), exact + width) << f;
  }
  EXPECT_EQ(h.Percentile(1.0), h.max_us());
}

TEST(LatencyHistogram, BeyondTheLastBinTheMaximumIsKept) {
  LatencyHistogram h;
  h.Record(10);
  h.Record(5'000'000);  // a 5 s stall
  EXPECT_EQ(h.Percentile(0.5), 11);
  EXPECT_EQ(h.Percentile(1.0), 5'000'000);
  EXPECT_EQ(h.BinCount(LatencyHistogram::kBins - 1), 1);
}

TEST(LatencyHistogram, CsvHasTheNonEmptyBinsAndCountsAddUp) {
  LatencyHistogram h;
  for (int64_t us : {3, 3, 250, 2100, 70000}) h.Record(us);
  const std::string path = csb::test::TempPath("latency.csv");
  ASSERT_TRUE(h.WriteCsv(path));
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "low_us,high_us,count");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  EXPECT_EQ(rows, (std::vector<std::string>{"3,4,2", "250,251,1", "2100,2150,1", "50000,70001,1"}));
  EXPECT_FALSE(h.WriteCsv("/nonexistent-dir/latency.csv"));
}

}  // namespace
}  // namespace csb
