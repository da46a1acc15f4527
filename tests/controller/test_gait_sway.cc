// The gait's sway: the first harmonic of the board's motion at the gait's phase, recovered from its velocity whatever
// the mean speed, and the CoM path on it that keeps the centre of pressure at the feet's centre (the linear inverted
// pendulum: y_c - y_c'' h / g = y_feet).
#include "csb/controller/gait_sway.h"

#include <cmath>

#include <gtest/gtest.h>

namespace csb::controller {
namespace {

constexpr double kDt = 0.0005;
constexpr double kGravity = 9.81;

// The feet sway by `amplitude` (m) along `axis` at phase + `lag` while the board rolls on at `mean` (m/s, world).
struct SwayingBoard {
  Eigen::Vector2d axis{1.0, 0.0};
  Eigen::Vector2d mean{0.0, 0.5};
  double amplitude = 0.02, lag = 0.7, w = 8.0;
  double Displacement(double phase) const { return amplitude * std::sin(phase + lag); }
  double Acceleration(double phase) const { return -w * w * Displacement(phase); }
  Eigen::Vector2d Velocity(double phase) const { return mean + amplitude * w * std::cos(phase + lag) * axis; }
};

double RunPeriods(GaitSway* sway, const SwayingBoard& b, double periods) {
  double phase = 0.0;
  const int ticks = static_cast<int>(std::lround(periods * 2.0 * M_PI / b.w / kDt));
  for (int k = 0; k < ticks; ++k) {
    phase = std::fmod(phase + b.w * kDt, 2.0 * M_PI);
    sway->Update(b.Velocity(phase), phase, b.w, kDt);
  }
  return phase;
}

TEST(GaitSway, RecoversTheSwayAtTheGaitPhaseAndIgnoresTheMeanSpeed) {
  SwayingBoard b;
  b.axis = Eigen::Vector2d(std::cos(0.4), std::sin(0.4));
  GaitSway sway;
  const double phase = RunPeriods(&sway, b, 2.3);
  for (int a = 0; a < 2; ++a) {
    EXPECT_NEAR(sway.displacement()[a], b.Displacement(phase) * b.axis[a], 0.01 * b.amplitude) << a;
    EXPECT_NEAR(sway.acceleration()[a], b.Acceleration(phase) * b.axis[a], 0.01 * b.amplitude * b.w * b.w) << a;
    EXPECT_NEAR(sway.velocity()[a], (b.Velocity(phase) - b.mean)[a], 0.01 * b.amplitude * b.w) << a;
  }
}

TEST(GaitSway, NoSwayBeforeAWholePeriodNorWithoutAGait) {
  SwayingBoard b;
  GaitSway sway;
  RunPeriods(&sway, b, 0.8);
  EXPECT_EQ(sway.displacement().norm(), 0.0);
  RunPeriods(&sway, b, 1.5);
  EXPECT_GT(sway.displacement().norm(), 0.0);
  sway.Update(b.Velocity(0.0), 0.0, 0.0, kDt);  // the gait stopped
  EXPECT_EQ(sway.displacement().norm(), 0.0);
  EXPECT_EQ(sway.Reference(0.86, kGravity, 1.0).offset.norm(), 0.0);
  sway.Update(Eigen::Vector2d(std::nan(""), 0.0), 0.0, 8.0, kDt);  // a bad sample forgets, never propagates
  EXPECT_TRUE(sway.Reference(0.86, kGravity, 1.0).offset.allFinite());
}

// On the CoM path the centre of pressure y_c - y_c'' h / g stays at the feet's centre through the whole period.
TEST(GaitSway, TheCoMPathKeepsTheCentreOfPressureAtTheFeet) {
  SwayingBoard b;
  b.axis = Eigen::Vector2d(0.0, 1.0);
  b.mean = Eigen::Vector2d(0.0, 0.4);
  const double h = 0.86;
  GaitSway sway;
  double phase = RunPeriods(&sway, b, 2.0);
  double worst = 0.0, worst_following = 0.0;
  for (int k = 0; k < 200; ++k) {
    phase = std::fmod(phase + b.w * kDt, 2.0 * M_PI);
    sway.Update(b.Velocity(phase), phase, b.w, kDt);
    const SwayReference r = sway.Reference(h, kGravity, 1.0);
    const double feet = b.Displacement(phase);  // the feet's centre, sway part
    const double com = feet + r.offset[1];      // the CoM on its path
    const double com_acc = r.acceleration[1];   // its acceleration, the feedforward
    worst = std::max(worst, std::fabs(com - com_acc * h / kGravity - feet));
    // A CoM that follows the feet moves the centre of pressure off them by the sway's acceleration times h / g.
    worst_following = std::max(worst_following, std::fabs(b.Acceleration(phase) * h / kGravity));
  }
  EXPECT_LT(worst, 0.02 * worst_following);
  EXPECT_GT(worst_following, 0.01);  // 0.02 m at 8 rad/s: a CoP swing of 0.11 m, beyond the 0.08 m half foot
}

TEST(GaitSway, ShareScalesTheReferenceAndZeroLeavesTheFeetToThePd) {
  SwayingBoard b;
  GaitSway sway;
  RunPeriods(&sway, b, 2.0);
  const double h = 0.86, ratio = b.w * b.w * h / kGravity, k = ratio / (1.0 + ratio);
  const SwayReference full = sway.Reference(h, kGravity, 1.0);
  EXPECT_NEAR(full.offset.x(), -k * sway.displacement().x(), 1e-12);
  EXPECT_NEAR(full.velocity.x(), -k * sway.velocity().x(), 1e-12);
  EXPECT_NEAR(full.acceleration.x(), (1.0 - k) * sway.acceleration().x(), 1e-12);
  const SwayReference half = sway.Reference(h, kGravity, 0.5);
  EXPECT_NEAR(half.offset.x(), 0.5 * full.offset.x(), 1e-12);
  const SwayReference none = sway.Reference(h, kGravity, 0.0);
  EXPECT_EQ(none.offset.norm() + none.velocity.norm() + none.acceleration.norm(), 0.0);
}

}  // namespace
}  // namespace csb::controller
