// The bridges' transport delay measure: the mean of the last 0.5 s of ages, each clamped to the controller's
// horizon limit; nothing measured before the first one or once none came for 100 ms.
#include "csb/transport_delay_window.h"

#include <gtest/gtest.h>

namespace csb {
namespace {

TEST(TransportDelayWindow, NothingIsMeasuredBeforeTheFirstAge) {
  const TransportDelayWindow window;
  EXPECT_FALSE(window.Measured(0));
  EXPECT_EQ(window.MeanUs(0), -1);
}

// 3 ms +- a sample of jitter in lockstep: ages of 6, 7 and 8 samples in turn average to 7 (3.5 ms).
TEST(TransportDelayWindow, IsTheMeanOfTheAges) {
  TransportDelayWindow window;
  for (int64_t k = 0; k < 300; ++k) window.Record(3000 + 500 * (k % 3), k);
  EXPECT_TRUE(window.Measured(299));
  EXPECT_EQ(window.MeanUs(299), 3500);
  window.Record(3001, 300);  // one more: the mean moves by its share, rounded to the microsecond
  EXPECT_EQ(window.MeanUs(300), (300 * 3500 + 3001 + 150) / 301);
}

// Only the last kWindowSamples count: a delay that grew half a second ago is all there is.
TEST(TransportDelayWindow, ForgetsAgesOlderThanItsWindow) {
  TransportDelayWindow window;
  int64_t k = 0;
  for (; k < 3000; ++k) window.Record(300, k);
  for (int i = 0; i < TransportDelayWindow::kWindowSamples - 1; ++i, ++k) window.Record(2300, k);
  EXPECT_EQ(window.MeanUs(k), (300 + 2300 * (TransportDelayWindow::kWindowSamples - 1) +
                               TransportDelayWindow::kWindowSamples / 2) /
                                  TransportDelayWindow::kWindowSamples);
  window.Record(2300, k);
  EXPECT_EQ(window.MeanUs(k), 2300);
  EXPECT_EQ(window.count(), TransportDelayWindow::kWindowSamples);
}

// A 10 s stall is one sample of at most the horizon limit, not 10 s in the mean; a negative age (a clock step) is 0.
TEST(TransportDelayWindow, ClampsEachAgeToTheHorizonLimit) {
  TransportDelayWindow window;
  window.Record(10'000'000, 0);
  EXPECT_EQ(window.MeanUs(0), TransportDelayWindow::kMaxDelayUs);
  window.Record(-5000, 1);
  EXPECT_EQ(window.MeanUs(1), TransportDelayWindow::kMaxDelayUs / 2);
}

// No answer for 100 ms (a controller gone, a blackout): the measure is stale, and the controller falls back.
TEST(TransportDelayWindow, NoAgeFor100msIsNoMeasurement) {
  TransportDelayWindow window;
  window.Record(400, 1000);
  EXPECT_EQ(window.MeanUs(1000 + TransportDelayWindow::kStaleSamples), 400);
  EXPECT_FALSE(window.Measured(1001 + TransportDelayWindow::kStaleSamples));
  EXPECT_EQ(window.MeanUs(1001 + TransportDelayWindow::kStaleSamples), -1);
  window.Record(600, 1300);  // answers again: measured again, over the whole window
  EXPECT_EQ(window.MeanUs(1300), 500);
}

}  // namespace
}  // namespace csb
