// The controller's safety monitor: the pelvis tilt of any quaternion, however scaled, and the verdicts built on it.
#include "csb/controller/safety_monitor.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace csb::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PelvisTilt, UnitQuaternions) {
  const double upright[4] = {1, 0, 0, 0};
  EXPECT_NEAR(PelvisTilt(upright), 0.0, 1e-12);
  const double roll90[4] = {std::sqrt(0.5), std::sqrt(0.5), 0, 0};
  EXPECT_NEAR(PelvisTilt(roll90), M_PI / 2, 1e-9);
  const double yaw90[4] = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};  // yaw is no tilt
  EXPECT_NEAR(PelvisTilt(yaw90), 0.0, 1e-9);
}

// Finding 6 of docs/reliability.md: squaring these components overflows to inf.
TEST(PelvisTilt, HugeQuaternionKeepsItsTilt) {
  const double roll90[4] = {5.9e170, 5.9e170, 0, 0};
  EXPECT_NEAR(PelvisTilt(roll90), M_PI / 2, 1e-9);
  const double upright[4] = {1e300, 0, 0, 0};
  EXPECT_NEAR(PelvisTilt(upright), 0.0, 1e-9);
}

TEST(PelvisTilt, TinyQuaternionKeepsItsTilt) {
  const double pitch60[4] = {1e-200 * std::cos(M_PI / 6), 0, 1e-200 * std::sin(M_PI / 6), 0};
  EXPECT_NEAR(PelvisTilt(pitch60), M_PI / 3, 1e-9);
}

TEST(PelvisTilt, ZeroOrNonFiniteQuaternionReadsAsFullyTilted) {
  const double zero[4] = {0, 0, 0, 0};
  EXPECT_EQ(PelvisTilt(zero), M_PI);
  const double inf[4] = {kInf, 0, 0, 0};
  EXPECT_EQ(PelvisTilt(inf), M_PI);
  const double nan[4] = {1, kNaN, 0, 0};
  EXPECT_EQ(PelvisTilt(nan), M_PI);
}

TEST(SafetyMonitor, OverflowingQuaternionTripsTheTiltEnvelope) {
  SafetyMonitor monitor(SafetySettings{20.0, 0.5, 4.0});
  BalanceState s;
  s.q.setZero();
  s.v.setZero();
  s.q[cassie_model::kPelvisQuaternionQ] = s.q[cassie_model::kPelvisQuaternionQ + 1] = 5.9e170;  // 90 deg of roll
  EXPECT_EQ(monitor.CheckState(s, 1000), SafetyVerdict::kTiltTrip);
  EXPECT_TRUE(monitor.tilt_tripped());
}

}  // namespace
}  // namespace csb::controller
