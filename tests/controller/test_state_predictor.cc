// The controller's delay compensation: the predictor carries a state forward over its horizon exactly as a motion
// at constant rates would move it, keeps the sample's clock and number, and is a copy when off; the horizon is the
// actuation delay plus the transport delay measured on the state (the configured one when none is, or when the
// config says so), within the horizon limit; the pelvis rate gain is scaled for a horizon beyond its tuned delay.
// (The config's checks of the delays are in test_controller_config.cc.)
#include "csb/controller/state_predictor.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <csb/cassie_joints.h>

namespace csb::controller {
namespace {

DelayCompensationSettings Settings(bool enabled, double actuation_ms, double transport_ms) {
  DelayCompensationSettings s;
  s.enabled = enabled;
  s.actuation_delay_ms = actuation_ms;
  s.transport_delay_measured = true;
  s.transport_delay_ms = transport_ms;
  s.rate_gain_tuned_delay_ms = 3.5;
  return s;
}

// A robot state moving at constant rates: pelvis and joints linear in t, yaw at yaw_rate about the vertical.
robot_state_t Moving(double t, double yaw_rate) {
  robot_state_t s{};
  s.utime = static_cast<int64_t>(std::llround(t * 1e6));
  s.sample_seq = static_cast<int64_t>(std::llround(t * 2000));
  const double v[3] = {0.4, -0.1, 0.05};
  for (int i = 0; i < 3; ++i) {
    s.pelvis_velocity[i] = v[i];
    s.pelvis_position[i] = (i == 2 ? 1.0 : 0.0) + v[i] * t;
  }
  s.pelvis_orientation[0] = std::cos(0.5 * yaw_rate * t);
  s.pelvis_orientation[3] = std::sin(0.5 * yaw_rate * t);
  s.pelvis_angular_velocity[2] = yaw_rate;  // about the pelvis's z, which is the world's here
  for (int j = 0; j < kNumLegJoints; ++j) {
    s.joint_velocity[j] = 0.1 * (j - 7);
    s.joint_position[j] = 0.2 + s.joint_velocity[j] * t;
  }
  return s;
}

TEST(StatePredictor, CarriesAConstantRateMotionToTheTimeTheTorqueActs) {
  StatePredictor predictor(Settings(true, 3.0, 3.5));
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.0065);
  const robot_state_t now = Moving(2.0, 0.8);
  const robot_state_t later = Moving(2.0065, 0.8);
  const robot_state_t& p = predictor.Predict(now);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(p.pelvis_position[i], later.pelvis_position[i], 1e-12) << i;
    EXPECT_EQ(p.pelvis_velocity[i], now.pelvis_velocity[i]);
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.pelvis_orientation[i], later.pelvis_orientation[i], 1e-12) << i;
  for (int j = 0; j < kNumLegJoints; ++j) {
    EXPECT_NEAR(p.joint_position[j], later.joint_position[j], 1e-12) << j;
    EXPECT_EQ(p.joint_velocity[j], now.joint_velocity[j]);
  }
  EXPECT_EQ(p.utime, now.utime);  // the sample's clock and number: the answer still names this sample
  EXPECT_EQ(p.sample_seq, now.sample_seq);
}

TEST(StatePredictor, TurnsTheOrientationByTheBodyRateNotTheWorldRate) {
  StatePredictor predictor(Settings(true, 5.0, 5.0));  // 10 ms
  robot_state_t s{};
  // Yawed by 90 degrees; a roll rate in the pelvis frame turns it about the world's y axis.
  s.pelvis_orientation[0] = std::sqrt(0.5);
  s.pelvis_orientation[3] = std::sqrt(0.5);
  s.pelvis_angular_velocity[0] = 10.0;  // 0.1 rad in 10 ms
  const robot_state_t& p = predictor.Predict(s);
  // Expected: rot_y(0.1) * rot_z(pi/2) in world terms = q_z * q_x(0.1) in body terms.
  const double c = std::cos(0.05), n = std::sin(0.05), r = std::sqrt(0.5);
  const double expected[4] = {r * c, r * n, r * n, r * c};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.pelvis_orientation[i], expected[i], 1e-12) << i;
  double norm = 0;
  for (double q : p.pelvis_orientation) norm += q * q;
  EXPECT_NEAR(norm, 1.0, 1e-14);
}

TEST(StatePredictor, CarriesTheBoardStateLikewise) {
  StatePredictor predictor(Settings(true, 3.0, 1.0));  // 4 ms
  board_state_t b{};
  b.utime = 77;
  b.sample_seq = 9;
  b.x = 1.0, b.y = 2.0, b.theta = 0.3, b.psi = -0.1, b.phi_b = 0.05, b.phi_f = -0.05;
  b.xd = 0.5, b.yd = -0.25, b.thetad = 1.0, b.psid = 2.0, b.phi_bd = -1.0, b.phi_fd = 1.5;
  b.speed = 0.55;
  const board_state_t& p = predictor.Predict(b);
  EXPECT_NEAR(p.x, 1.002, 1e-15);
  EXPECT_NEAR(p.y, 1.999, 1e-15);
  EXPECT_NEAR(p.theta, 0.304, 1e-15);
  EXPECT_NEAR(p.psi, -0.092, 1e-15);
  EXPECT_NEAR(p.phi_b, 0.046, 1e-15);
  EXPECT_NEAR(p.phi_f, -0.044, 1e-15);
  EXPECT_EQ(p.xd, b.xd);
  EXPECT_EQ(p.speed, b.speed);
  EXPECT_EQ(p.utime, 77);
  EXPECT_EQ(p.sample_seq, 9);
}

TEST(StatePredictor, OffIsTheMeasuredStateUnchanged) {
  StatePredictor predictor(Settings(false, 3.0, 3.0));
  EXPECT_EQ(predictor.horizon_s(), 0.0);
  const robot_state_t now = Moving(1.0, 0.5);
  const robot_state_t& p = predictor.Predict(now);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.pelvis_position[i], now.pelvis_position[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(p.pelvis_orientation[i], now.pelvis_orientation[i]);
  for (int j = 0; j < kNumLegJoints; ++j) EXPECT_EQ(p.joint_position[j], now.joint_position[j]);
}

TEST(StatePredictor, ANonFiniteRateLeavesTheOrientationToTheSafetyMonitor) {
  StatePredictor predictor(Settings(true, 3.0, 0.0));
  robot_state_t s{};
  s.pelvis_orientation[0] = 1.0;
  s.pelvis_angular_velocity[1] = NAN;
  s.pelvis_velocity[0] = NAN;
  const robot_state_t& p = predictor.Predict(s);
  EXPECT_EQ(p.pelvis_orientation[0], 1.0);  // not turned into NaN by the prediction
  EXPECT_TRUE(std::isnan(p.pelvis_position[0]));  // a NaN rate still shows: the monitor damps on it
}

robot_state_t WithMeasuredDelay(int32_t delay_us) {
  robot_state_t s = Moving(1.0, 0.5);
  s.transport_delay_measured = true;
  s.transport_delay_us = delay_us;
  return s;
}

// The horizon follows the transport delay each state carries; a state without one (the bridge has measured
// nothing recent) takes the configured delay again.
TEST(StatePredictor, TheHorizonIsTheActuationDelayPlusTheMeasuredTransportDelay) {
  StatePredictor predictor(Settings(true, 3.0, 0.5));
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.0035);  // before any state: the configured delays
  EXPECT_FALSE(predictor.on_measured_delay());
  EXPECT_TRUE(predictor.UpdateHorizon(WithMeasuredDelay(3250)));
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.00625);
  EXPECT_TRUE(predictor.on_measured_delay());
  EXPECT_FALSE(predictor.UpdateHorizon(WithMeasuredDelay(3250)));  // unchanged
  // The prediction is over the new horizon.
  const robot_state_t now = WithMeasuredDelay(3250);
  EXPECT_NEAR(predictor.Predict(now).pelvis_position[0], now.pelvis_position[0] + 0.00625 * 0.4, 1e-15);
  EXPECT_TRUE(predictor.UpdateHorizon(WithMeasuredDelay(0)));  // plain lockstep: the torque delay alone
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.003);
  robot_state_t unmeasured = WithMeasuredDelay(9999);
  unmeasured.transport_delay_measured = false;
  EXPECT_TRUE(predictor.UpdateHorizon(unmeasured));
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.0035);
  EXPECT_FALSE(predictor.on_measured_delay());
}

TEST(StatePredictor, AConfiguredTransportDelayIgnoresTheMeasurement) {
  DelayCompensationSettings configured = Settings(true, 3.0, 3.5);
  configured.transport_delay_measured = false;
  StatePredictor predictor(configured);
  EXPECT_FALSE(predictor.UpdateHorizon(WithMeasuredDelay(200)));
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.0065);
  EXPECT_FALSE(predictor.on_measured_delay());
  StatePredictor off(Settings(false, 3.0, 3.5));  // compensation off: no horizon whatever is measured
  EXPECT_FALSE(off.UpdateHorizon(WithMeasuredDelay(2000)));
  EXPECT_EQ(off.horizon_s(), 0.0);
}

// A measured delay beyond the limit of a useful prediction (a stalled link) is clamped to it.
TEST(StatePredictor, TheMeasuredHorizonStopsAtTheLimit) {
  StatePredictor predictor(Settings(true, 3.0, 0.5));
  EXPECT_TRUE(predictor.UpdateHorizon(WithMeasuredDelay(400000)));
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 1e-3 * kMaxPredictionHorizonMs);
  EXPECT_TRUE(predictor.UpdateHorizon(WithMeasuredDelay(-7)));  // never shorter than the actuation delay
  EXPECT_DOUBLE_EQ(predictor.horizon_s(), 0.003);
}

// The pelvis rate gain keeps its crossover-times-delay: halved when the horizon is twice the tuned delay, and
// never raised above the configured gain for a shorter horizon.
TEST(RateGainScale, ThePelvisRateGainShrinksWithTheHorizonBeyondItsTunedDelay) {
  const DelayCompensationSettings on = Settings(true, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(RateGainScale(on, 0.007), 0.5);    // 7 ms against the tuned 3.5 ms
  EXPECT_DOUBLE_EQ(RateGainScale(on, 0.0065), 3.5 / 6.5);
  EXPECT_EQ(RateGainScale(on, 0.0035), 1.0);          // the delay the gain was tuned at
  EXPECT_EQ(RateGainScale(on, 0.003), 1.0);           // shorter: the configured gain
  EXPECT_EQ(RateGainScale(Settings(false, 3.0, 4.0), 0.007), 1.0);  // no compensation: the config's gains
}

}  // namespace
}  // namespace csb::controller
