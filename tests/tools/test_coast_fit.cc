// The coast-down fit of tools/identify on board trajectories made here from the closed form of a coast with known
// losses, with the rider's sway and sensor-like noise on the speed.
#include "coast_fit.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <csb/snakeboard/parameters_yaml.h>

namespace csb::identify {
namespace {

struct Coast {
  double crr = 0.005, damping = 0.002, slope = 0.0;  // the truth
  double heading = 1.3, u0 = 1.0, duration = 12.0;
  double sway = 0.0, noise = 0.0;                     // m/s: the rider's 1.3 Hz sway, white noise
  double direction = 1.0;                             // -1: rolling backwards
};

// u(t) = (u0 + c/b) exp(-b t) - c/b with c = g (sin(slope) + cos(slope) Crr), 500 Hz, until it stops.
BoardTrajectory Make(const Coast& k) {
  BoardTrajectory tr;
  tr.channel = "SIM_GROUND_TRUTH";
  const double g = 9.81, c = g * (std::sin(k.slope) + std::cos(k.slope) * k.crr), b = k.damping;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (double t = 0.0; t <= k.duration; t += 0.002) {
    const double u = b > 0 ? (k.u0 + c / b) * std::exp(-b * t) - c / b : k.u0 - c * t;
    const double measured = std::max(u, 0.0) + k.sway * std::sin(2 * M_PI * 1.3 * t) + k.noise * normal(rng);
    snakeboard::Vector6 q = snakeboard::Vector6::Zero(), qd = snakeboard::Vector6::Zero();
    q[snakeboard::kTheta] = k.heading;
    qd[snakeboard::kX] = k.direction * measured * std::cos(k.heading);
    qd[snakeboard::kY] = k.direction * measured * std::sin(k.heading);
    qd[snakeboard::kPhiF] = 0.01 * std::sin(3.0 * t);
    tr.t.push_back(t);
    tr.q.push_back(q);
    tr.qd.push_back(qd);
  }
  return tr;
}

TEST(CoastFit, RecoversRollingResistanceAndDampingFromANoisySwayingCoast) {
  for (double crr : {0.005, 0.01}) {
    SCOPED_TRACE(crr);
    Coast k;
    k.crr = crr;
    k.duration = 25.0;  // to the stop: 19.6 s at Crr 0.005
    k.sway = 0.02;
    k.noise = 0.005;
    const CoastResult r = FitCoastDown(Make(k), CoastOptions{});
    ASSERT_EQ(r.error, "");
    EXPECT_NEAR(r.rolling_resistance / crr, 1.0, 0.03);
    EXPECT_NEAR(r.rolling_damping, 0.002, 0.002);
    EXPECT_LT(r.rolling_resistance_std, 0.03 * crr);
    EXPECT_NEAR(r.fit_from, 1.0, 0.002);
    EXPECT_GT(r.start_speed, 0.9);
    EXPECT_LT(r.end_speed, 0.15) << "the fit runs to the stop";
    EXPECT_NEAR(r.pad_rate_mean_abs_f, 0.01 * 2 / M_PI, 0.001);
    EXPECT_EQ(r.pad_rate_mean_abs_b, 0.0);
  }
}

TEST(CoastFit, ExactCoastIsFittedExactly) {
  Coast k;
  k.crr = 0.008;
  k.damping = 0.01;
  const CoastResult r = FitCoastDown(Make(k), CoastOptions{});
  ASSERT_EQ(r.error, "");
  // The trapezoidal distance is the only approximation: 2 ms steps.
  EXPECT_NEAR(r.rolling_resistance, 0.008, 1e-6);
  EXPECT_NEAR(r.rolling_damping, 0.01, 1e-5);
  EXPECT_LT(r.rms_speed_residual, 1e-6);
}

TEST(CoastFit, KnownSlopeIsTakenOutAndABackwardCoastIsFitted) {
  Coast k;
  k.slope = 0.003;  // uphill: g sin(0.003) = 0.029 m/s^2 on top of the rolling resistance
  k.direction = -1.0;
  CoastOptions o;
  o.slope = 0.003;
  const CoastResult r = FitCoastDown(Make(k), o);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.direction, -1.0);
  EXPECT_NEAR(r.rolling_resistance, 0.005, 1e-5);
  EXPECT_NEAR(r.constant_deceleration, 9.81 * (std::sin(0.003) + std::cos(0.003) * 0.005), 1e-5);
  // The same coast taken as flat: the slope shows up as rolling resistance.
  const CoastResult flat = FitCoastDown(Make(k), CoastOptions{});
  EXPECT_NEAR(flat.rolling_resistance, 0.005 + 0.003, 2e-5);
}

TEST(CoastFit, WithoutDampingTheConstantPartTakesTheWholeLoss) {
  Coast k;
  k.damping = 0.0;
  CoastOptions o;
  o.fit_damping = false;
  const CoastResult r = FitCoastDown(Make(k), o);
  ASSERT_EQ(r.error, "");
  EXPECT_NEAR(r.rolling_resistance, 0.005, 1e-6);
  EXPECT_EQ(r.rolling_damping, 0.0);
}

// A real log holds more than the coast: --skip and --until cut it out.
TEST(CoastFit, SkipAndUntilCutTheCoastOutOfALongerLog) {
  CoastOptions o;
  o.skip_s = 3.0;
  o.until_s = 7.0;
  const CoastResult r = FitCoastDown(Make(Coast{}), o);
  ASSERT_EQ(r.error, "");
  EXPECT_NEAR(r.fit_from, 3.0, 0.002);
  EXPECT_NEAR(r.fit_to, 7.0, 0.002);
  EXPECT_NEAR(r.samples, 2001, 1);  // 500 Hz over 4 s
  EXPECT_NEAR(r.rolling_resistance, 0.005, 1e-5);
}

TEST(CoastFit, WhatIsNotACoastDownIsRefusedWithTheReason) {
  Coast still;
  still.u0 = 0.05;
  EXPECT_NE(FitCoastDown(Make(still), CoastOptions{}).error.find("not a coast-down: the board rolls at 0.0"),
            std::string::npos);
  Coast short_log;
  short_log.duration = 1.5;
  EXPECT_NE(FitCoastDown(Make(short_log), CoastOptions{}).error.find("coasts for only 0.50 s"), std::string::npos);
  CoastOptions late;
  late.skip_s = 20.0;
  EXPECT_NE(FitCoastDown(Make(Coast{}), late).error.find("nothing after the first 20.00 s"), std::string::npos);
  Coast stops_at_once;
  stops_at_once.u0 = 0.7;
  stops_at_once.crr = 0.05;  // 0.49 m/s^2: below 0.1 m/s 1.22 s after the start
  EXPECT_NE(FitCoastDown(Make(stops_at_once), CoastOptions{}).error.find("coasts for only"), std::string::npos);
}

// The number after "KEY: " in text (NaN when the key is not there).
double ValueOf(const std::string& text, const std::string& key) {
  const size_t at = text.find(key + ": ");
  return at == std::string::npos ? NAN : std::stod(text.substr(at + key.size() + 2));
}

TEST(CoastFit, YamlHasTheLossesTheControllerLoadsAndTheFitRecord) {
  const CoastResult r = FitCoastDown(Make(Coast{}), CoastOptions{});
  ASSERT_EQ(r.error, "");
  const std::string yaml = CoastYaml(r, CoastOptions{}, "run.lcmlog", "SIM_GROUND_TRUTH");
  const std::string section = yaml.substr(yaml.find("snakeboard:\n"));
  EXPECT_NEAR(ValueOf(section, "  rolling_resistance"), 0.005, 1e-6) << yaml;
  EXPECT_NEAR(ValueOf(section, "  rolling_damping"), 0.002, 1e-5) << yaml;
  EXPECT_LT(section.find("rolling_damping"), section.find("coast:")) << "both losses in the snakeboard section";
  EXPECT_NEAR(ValueOf(yaml, "slope_assumed"), 0.0, 0.0) << yaml;
  EXPECT_NE(yaml.find("pivot_friction: not identified"), std::string::npos) << yaml;
  EXPECT_NE(CoastSummary(r).find("rolling resistance 0.0050"), std::string::npos) << CoastSummary(r);
  // As the controller and the planner read it: the losses replace theirs, every other parameter stays.
  snakeboard::Parameters params;
  params.l = 0.112;
  ASSERT_EQ(snakeboard::ParseParametersYaml(yaml, &params), "");
  EXPECT_NEAR(params.rolling_resistance, 0.005, 1e-6);
  EXPECT_NEAR(params.rolling_damping, 0.002, 1e-5);
  EXPECT_EQ(params.l, 0.112);
  // With an earlier fit as the base: its parameters and the losses in one section.
  snakeboard::Parameters base;
  base.l = 0.112, base.Jr = 0.0726;
  const std::string merged = CoastYaml(r, CoastOptions{}, "run.lcmlog", "SIM_GROUND_TRUTH", base);
  snakeboard::Parameters loaded;
  ASSERT_EQ(snakeboard::ParseParametersYaml(merged, &loaded), "");
  EXPECT_EQ(loaded.l, 0.112);
  EXPECT_EQ(loaded.Jr, 0.0726);
  EXPECT_EQ(loaded.rolling_resistance, r.rolling_resistance);
  EXPECT_EQ(loaded.rolling_damping, r.rolling_damping);
}

}  // namespace
}  // namespace csb::identify
