// The one-period sliding mean the steering loops act on: it must remove a rocking at the gait frequency exactly,
// keep a ramp's slope, and not drift over a long ride.
#include "csb/controller/cycle_average.h"

#include <cmath>

#include <gtest/gtest.h>

namespace csb::controller {
namespace {

constexpr double kDt = 0.0005;  // 2 kHz
constexpr double kW = 6.0;      // rad/s, gait frequency
const int kWindow = static_cast<int>(std::lround(2 * M_PI / kW / kDt));

TEST(CycleAverage, RemovesTheRockingAtTheGaitFrequencyAndKeepsTheRamp) {
  CycleAverage avg;
  const double rate = 0.3, rock = 0.12;
  double t = 0;
  for (int k = 0; k < 4 * kWindow; ++k, t += kDt) avg.Push(1.0 + rate * t + rock * std::sin(kW * t), kWindow, kDt);
  t -= kDt;
  // The mean of a ramp over one period is the ramp at the middle of the window.
  const double middle = t - 0.5 * (kWindow - 1) * kDt;
  EXPECT_NEAR(avg.mean(), 1.0 + rate * middle, 1e-3 * rock);
  EXPECT_NEAR(avg.rate(), rate, 2e-3);
  EXPECT_EQ(avg.count(), kWindow);
}

TEST(CycleAverage, ShorterWindowDropsTheOldestSamples) {
  CycleAverage avg;
  for (int k = 0; k < 100; ++k) avg.Push(k, 100, kDt);
  EXPECT_DOUBLE_EQ(avg.mean(), 49.5);
  avg.Push(100, 10, kDt);  // window shrinks: samples 91..100 remain
  EXPECT_EQ(avg.count(), 10);
  EXPECT_DOUBLE_EQ(avg.mean(), 95.5);
  EXPECT_NEAR(avg.rate(), 1.0 / kDt, 1e-6);
}

TEST(CycleAverage, HoursOfSamplesDoNotDriftTheRunningSum) {
  CycleAverage avg;
  // A large offset with small wiggles: the worst case for a running sum (1 h at 2 kHz would be 7.2 M samples;
  // 2 M samples wrap the ring over a hundred times).
  double last_mean = 0;
  for (int k = 0; k < 2000000; ++k) {
    avg.Push(1000.0 + 1e-3 * std::sin(0.37 * k), kWindow, kDt);
    last_mean = avg.mean();
  }
  EXPECT_NEAR(last_mean, 1000.0, 2e-6);
}

TEST(CycleAverage, WindowIsClampedToTheStorage) {
  CycleAverage avg;
  for (int k = 0; k < CycleAverage::kCapacity + 10; ++k) avg.Push(1.0, 10 * CycleAverage::kCapacity, kDt);
  EXPECT_EQ(avg.count(), CycleAverage::kCapacity);
  avg.Push(2.0, 0, kDt);  // a window below one keeps the newest sample only
  EXPECT_EQ(avg.count(), 1);
  EXPECT_DOUBLE_EQ(avg.mean(), 2.0);
  EXPECT_DOUBLE_EQ(avg.rate(), 0.0);
}

}  // namespace
}  // namespace csb::controller
