// The riding gaits and outer loops with the shipped settings: the gait's shape and joint-range limit, the sign of
// the steering loops, the slew limits, the lean into a turn, and what happens when the operator goes quiet.
#include "csb/controller/ride_planner.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "csb/controller/controller_config.h"
#include "csb/controller/lcm_adapters.h"
#include "csb/controller/operator_command_gate.h"

namespace csb::controller {
namespace {

constexpr double kDt = 0.0005;
constexpr int64_t kTickUs = 500;

class RidePlannerTest : public ::testing::Test {
 protected:
  RidePlannerTest()
      : settings_(LoadControllerConfig(CSB_CONTROLLER_CONFIG).ride),
        planner_(settings_),
        gate_(settings_.operator_timeout) {
    cmd_.mode = operator_command_t::MODE_RIDE;
    cmd_.desired_heading = M_PI / 2;
    board_.theta = M_PI / 2;
    board_.speed = 0.5;
    board_.yd = 0.5;
  }
  // Runs for `seconds`, refreshing the operator command (stamped now) every 20 ms like the operator does; the
  // operator gate judges each command and its freshness on the tick's clock, as in the controller node.
  void Run(double seconds, bool refresh_operator = true) {
    const int ticks = static_cast<int>(std::lround(seconds / kDt));
    for (int k = 0; k < ticks; ++k) {
      utime_ += kTickUs;
      cmd_.desired_heading += turn_rate_ * kDt;  // a turning command that the board follows exactly
      board_.theta += turn_rate_ * kDt;
      gate_.OnStateTime(utime_);
      if (refresh_operator && utime_ % 20000 == 0) {
        cmd_.utime = utime_;
        ASSERT_EQ(gate_.Check(cmd_), OperatorVerdict::kAccepted);
        RideCommand command;
        FromMessage(cmd_, &command);
        planner_.SetCommand(command, PathOf(cmd_));
      }
      const double previous_offset = debug_.offset;
      planner_.Update(utime_, true, gate_.CommandFresh(), board_, hip_yaw_, &ref_, &debug_);
      max_offset_step_ = std::max(max_offset_step_, std::fabs(debug_.offset - previous_offset));
      max_joint_ = std::max({max_joint_, std::fabs(ref_.hip_yaw[0]), std::fabs(ref_.hip_yaw[1])});
    }
  }
  // Asked forward and driving forward at 0.3 m/s, then the board kicked backwards near rest (feet slipping on the
  // pads): the thrust still drives forward. Braking is judged against the asked direction, so this is not braking.
  void KickBackwardsWhileDriving() {
    cmd_.desired_speed = 1.5;
    board_.speed = board_.yd = 0.3;
    Run(3.0);
    ASSERT_GT(debug_.amplitude, 0.0);
    board_.speed = board_.yd = -0.15;
    Run(0.01);
    ASSERT_GT(debug_.amplitude, 0.0);
  }

  RideSettings settings_;
  RidePlanner planner_;
  OperatorCommandGate gate_;
  operator_command_t cmd_{};
  BoardState board_{};
  BalanceReference ref_{};
  RideDebug debug_{};
  std::array<double, 2> hip_yaw_{};  // measured (left, right)
  int64_t utime_ = 0;
  double max_offset_step_ = 0, max_joint_ = 0, turn_rate_ = 0;
};

TEST_F(RidePlannerTest, DriveGaitSwingsTheFrontPadInPhaseWithTheRotorWithinTheHipYawRange) {
  cmd_.speed_loop = true;  // far below the desired speed: full thrust
  cmd_.desired_speed = 1.5;
  Run(3.0);
  const double c = debug_.offset, sn = std::sin(debug_.phase);
  EXPECT_NEAR(debug_.amplitude, settings_.amplitude_max, 1e-12);
  const double ar = debug_.rotor_amplitude, ap = debug_.pad_amplitude;
  EXPECT_GT(ar, 0.05);
  EXPECT_GT(ap, 0.1);
  EXPECT_NEAR(ref_.psi, ar * sn, 1e-12);
  const int front = settings_.front_pad_left_leg ? 0 : 1;
  // The pads follow the feet: phi_f = psi + q_f swings by 2 a_p in phase with the rotor, phi_b = psi + q_b holds -c.
  EXPECT_NEAR(ref_.psi + ref_.hip_yaw[front], c + 2 * ap * sn, 1e-12);
  EXPECT_NEAR(ref_.psi + ref_.hip_yaw[1 - front], -c, 1e-12);
  EXPECT_LE(max_joint_, settings_.hip_yaw_limit + 1e-12);
}

// At speed the rotor's swing is held to the lateral budget of the board's rocking, v w board_yaw_per_rotor a_r.
TEST_F(RidePlannerTest, RotorSwingShrinksWithSpeedToTheRockingBudget) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;
  board_.speed = board_.yd = 1.0;
  Run(3.0);
  const double rocking = 1.0 * debug_.frequency * settings_.board_yaw_per_rotor * debug_.rotor_amplitude;
  EXPECT_NEAR(rocking, settings_.swing_acceleration_max, 1e-9);
  EXPECT_LE(debug_.rotor_amplitude * debug_.frequency * debug_.frequency, settings_.rotor_acceleration_max + 1e-9);
}

// In a turn the feet carry the turn's lateral acceleration v^2 tan(c) / l as well: the gait's swing gets what is
// left of the budget, so the rotor's rocking and the pad's swing shrink.
TEST_F(RidePlannerTest, TurningLeavesTheGaitLessOfTheLateralBudget) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;
  board_.speed = board_.yd = 0.8;
  Run(3.0);
  const double straight_rotor = debug_.rotor_amplitude, straight_pad = debug_.pad_amplitude;
  cmd_.heading_loop = true;
  cmd_.desired_heading_rate = turn_rate_ = 0.3;  // rad/s, a left turn the board follows exactly
  Run(3.0);
  const double c = debug_.offset;
  ASSERT_GT(std::fabs(c), 0.05);
  const double turn = 0.8 * 0.8 * std::fabs(std::tan(c)) / settings_.half_axle_distance;
  const double left = std::max(0.0, settings_.swing_acceleration_max - turn);
  EXPECT_LT(debug_.rotor_amplitude, straight_rotor);
  EXPECT_LT(std::fabs(debug_.pad_amplitude), std::fabs(straight_pad));
  const double rocking = 0.8 * debug_.frequency * settings_.board_yaw_per_rotor * debug_.rotor_amplitude;
  EXPECT_NEAR(rocking, left, 1e-9);
}

// The board swaying at the gait frequency moves the CoM reference off the feet's centre after one period, against
// the sway (gait_sway.h); a board rolling straight and steady leaves it there.
TEST_F(RidePlannerTest, TheCoMReferenceRidesOutTheBoardsSway) {
  settings_.sway_anticipation = 1.0;  // shipped off (docs/controller.md): the mechanism, at full share
  planner_ = RidePlanner(settings_);
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.5;
  Run(2.0);
  EXPECT_LT(ref_.sway_offset.norm(), 1e-6);
  double worst = 0.0;
  for (int k = 0; k < 8000; ++k) {
    board_.xd = 0.02 * debug_.frequency * std::cos(debug_.phase);  // 2 cm of sway along world x, in phase
    Run(kDt);
    if (k > 6000) worst = std::min(worst, ref_.sway_offset.x() * std::sin(debug_.phase));
  }
  EXPECT_LT(worst, -0.005);  // opposite the sway, a large share of its 0.02 m
  EXPECT_GT(worst, -0.02);
}

// Over a long prediction horizon the sway's share fades out: full at the robot's own 3.5 ms, none past the second
// fade horizon, half-way between them half.
TEST_F(RidePlannerTest, TheSwayShareFadesOutOverALongPredictionHorizon) {
  settings_.sway_anticipation = 1.0;
  const double lo = settings_.sway_fade_horizon_ms[0], hi = settings_.sway_fade_horizon_ms[1];
  ASSERT_GT(lo, 3.5);
  double amplitude[3] = {0, 0, 0};
  const double horizons_ms[3] = {3.5, 0.5 * (lo + hi), hi + 0.5};
  for (int h = 0; h < 3; ++h) {
    planner_ = RidePlanner(settings_);
    planner_.SetPredictionHorizon(1e-3 * horizons_ms[h]);
    cmd_.speed_loop = true;
    cmd_.desired_speed = 0.5;
    for (int k = 0; k < 8000; ++k) {
      board_.xd = 0.02 * debug_.frequency * std::cos(debug_.phase);
      Run(kDt);
      if (k > 6000) amplitude[h] = std::max(amplitude[h], std::fabs(ref_.sway_offset.x()));
    }
  }
  EXPECT_GT(amplitude[0], 0.005);
  EXPECT_NEAR(amplitude[1], 0.5 * amplitude[0], 0.05 * amplitude[0]);
  EXPECT_EQ(amplitude[2], 0.0);
}

TEST_F(RidePlannerTest, WithTheShareAtZeroTheCoMFollowsTheFeet) {
  settings_.sway_anticipation = 0.0;
  planner_ = RidePlanner(settings_);
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.5;
  for (int k = 0; k < 8000; ++k) {
    board_.xd = 0.02 * debug_.frequency * std::cos(debug_.phase);
    Run(kDt);
    ASSERT_EQ(ref_.sway_offset.norm() + ref_.sway_velocity.norm() + ref_.sway_acceleration.norm(), 0.0);
  }
}

// Braking is not the forward gait half a period later: the back pad swings in phase with the rotor and the front
// pad holds still, which pushes the board towards its back pad (common/snakeboard, tests/snakeboard).
TEST_F(RidePlannerTest, BrakingGaitSwingsTheBackPadInPhaseWithTheRotor) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.0;
  board_.speed = 0.6;
  Run(3.0);
  EXPECT_NEAR(debug_.amplitude, -settings_.amplitude_max, 1e-12);
  const double c = debug_.offset, sn = std::sin(debug_.phase);
  const double ar = debug_.rotor_amplitude, ap = debug_.pad_amplitude;
  EXPECT_GT(ar, 0.05);
  EXPECT_LT(ap, -0.05);
  EXPECT_NEAR(ref_.psi, ar * sn, 1e-12);
  const int front = settings_.front_pad_left_leg ? 0 : 1;
  EXPECT_NEAR(ref_.psi + ref_.hip_yaw[front], c, 1e-12);
  EXPECT_NEAR(ref_.psi + ref_.hip_yaw[1 - front], -c + 2 * std::fabs(ap) * sn, 1e-12);
  EXPECT_LE(max_joint_, settings_.hip_yaw_limit + 1e-12);
}

// The braking swing has its own limit: near rest and at 0.3 m/s (below the no-slip limit) the back pad swings to
// brake_pad_amplitude_max while braking, the front pad to pad_amplitude_max while driving; each at full command.
TEST_F(RidePlannerTest, BrakingSwingHasItsOwnLimit) {
  ASSERT_GT(settings_.brake_pad_amplitude_max, settings_.pad_amplitude_max);
  cmd_.speed_loop = true;
  board_.speed = board_.yd = 0.3;
  cmd_.desired_speed = 1.5;
  Run(3.0);
  ASSERT_NEAR(debug_.amplitude, settings_.amplitude_max, 1e-12);
  EXPECT_NEAR(debug_.pad_amplitude, settings_.pad_amplitude_max, 1e-12);
  cmd_.desired_speed = 0.0;
  Run(3.0);
  ASSERT_NEAR(debug_.amplitude, -settings_.amplitude_max, 1e-12);
  EXPECT_NEAR(debug_.pad_amplitude, -settings_.brake_pad_amplitude_max, 1e-12);
  EXPECT_LE(max_joint_, settings_.hip_yaw_limit + 1e-12);
  board_.speed = board_.yd = -0.3;  // riding backwards the same command drives: the driving limit again
  Run(0.1);
  EXPECT_NEAR(debug_.pad_amplitude, -settings_.pad_amplitude_max, 1e-12);
  ASSERT_NO_FATAL_FAILURE(KickBackwardsWhileDriving());
  EXPECT_NEAR(debug_.pad_amplitude, settings_.pad_amplitude_max, 1e-12);  // the driving limit
}

TEST_F(RidePlannerTest, GaitIsFasterAtSpeed) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.0;
  board_.speed = 0.0;
  Run(0.5);
  EXPECT_NEAR(debug_.frequency, settings_.frequency, 1e-12);
  board_.speed = settings_.frequency_full_speed;
  Run(0.5);
  EXPECT_NEAR(debug_.frequency, settings_.frequency_max, 1e-12);
  EXPECT_GT(settings_.frequency_max, settings_.frequency);
}

TEST_F(RidePlannerTest, SpeedLoopDrivesWhenSlowAndBrakesWhenFast) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.5;
  board_.speed = 0.3;
  Run(2.0);
  EXPECT_GT(debug_.amplitude, 0.3 * settings_.amplitude_max);
  board_.speed = 0.8;
  Run(3.0);
  EXPECT_LT(debug_.amplitude, -0.3 * settings_.amplitude_max);
}

TEST_F(RidePlannerTest, HeadingLeftOfTheCommandSteersRightAtTheSlewRate) {
  cmd_.heading_loop = true;
  board_.theta = M_PI / 2 + 0.3;  // pointing left of the desired heading
  Run(2.0);
  EXPECT_LT(debug_.offset, -0.05);
  EXPECT_GE(debug_.offset, -settings_.offset_max - 1e-12);
  EXPECT_LE(max_offset_step_, settings_.offset_rate * kDt + 1e-12);
  board_.theta = M_PI / 2 - 0.3;
  Run(2.0);
  EXPECT_GT(debug_.offset, 0.05);
}

TEST_F(RidePlannerTest, TurnFeedforwardSteersBeforeAnyHeadingError) {
  cmd_.heading_loop = true;
  cmd_.desired_heading_rate = turn_rate_ = 0.2;  // the circle: a left turn at 0.2 rad/s, followed exactly
  Run(2.0);
  const double expected = std::atan(settings_.half_axle_distance * 0.2 / board_.speed);
  // Within what the 20 ms steps of the operator's heading leave as error: 0.2 rad/s x 10 ms on average.
  EXPECT_NEAR(debug_.offset, expected,
              std::atan(settings_.half_axle_distance * settings_.k_heading * 0.2 * 0.02 / board_.speed));
}

// The board turns at v tan(c) / l: the same heading error asks for half the steering at twice the speed, and for
// the opposite steering when the board rolls backwards.
TEST_F(RidePlannerTest, HeadingLoopIsScheduledWithTheSignedSpeed) {
  cmd_.heading_loop = true;
  board_.theta = M_PI / 2 + 0.1;
  board_.speed = 0.5;
  Run(2.0);
  const double at_half = debug_.offset;
  ASSERT_LT(at_half, -0.01);
  board_.speed = 1.0;
  Run(2.0);
  EXPECT_NEAR(std::tan(debug_.offset), 0.5 * std::tan(at_half), 1e-6);
  board_.speed = -0.5;
  Run(2.0);
  EXPECT_NEAR(debug_.offset, -at_half, 1e-6);
}

TEST_F(RidePlannerTest, LateralLoopSteersBackTowardsThePath) {
  cmd_.lateral_loop = true;
  cmd_.desired_lateral = 0.0;
  board_.x = 0.3;  // moving along +y, 0.3 m to the right (+x) of the path: turn left
  Run(2.0);
  EXPECT_GT(debug_.offset, 0.05);
}

TEST_F(RidePlannerTest, SpeedIntegralRemovesTheSteadyOffsetWithoutWindingUp) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.5;
  board_.speed = 0.48;  // a steady 2 cm/s short: the proportional law alone asks for kv * 0.02
  Run(1.0);
  const double proportional = settings_.kv * 0.02;
  EXPECT_GT(debug_.amplitude, proportional + 0.5 * settings_.ki_speed * 0.02 * 1.0);
  Run(20.0);
  EXPECT_NEAR(debug_.amplitude, settings_.amplitude_max, 1e-9);  // the integral has pushed it to the limit
  // Saturated for 20 s, the integral did not wind past the limit: above the command the gait brakes at once.
  board_.speed = 0.6;
  Run(2 * settings_.amplitude_max / settings_.amplitude_rate);
  EXPECT_LT(debug_.amplitude, 0.0);
}

TEST_F(RidePlannerTest, WithoutTheSpeedLoopTheBoardCoasts) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;
  Run(2.0);
  ASSERT_GT(debug_.amplitude, 0.1);
  cmd_.speed_loop = false;
  Run(settings_.amplitude_max / settings_.amplitude_rate + 0.1);
  EXPECT_NEAR(debug_.amplitude, 0.0, 1e-9);
}

TEST_F(RidePlannerTest, NoSlipLimitShrinksTheGaitAtSpeed) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;
  board_.speed = board_.yd = 1.2;
  Run(3.0);
  // The front pad's swing of 2a carries the feet sideways by v^2 tan(2a) / 2l: held at the configured budget.
  const double a = std::fabs(debug_.pad_amplitude);
  EXPECT_LT(a, settings_.amplitude_max);
  const double swing = 1.2 * 1.2 * std::tan(2 * a) / (2 * settings_.half_axle_distance);
  EXPECT_NEAR(swing, settings_.swing_acceleration_max, 1e-6);
}

TEST_F(RidePlannerTest, LeansIntoTheTurnByTheCentripetalAngle) {
  cmd_.heading_loop = true;
  cmd_.lean = true;
  board_.theta = M_PI / 2 - 0.5;  // a large heading error: saturated left steering
  Run(2.0);
  ASSERT_GT(debug_.offset, 0.1);
  const double curvature = std::tan(debug_.offset) / settings_.half_axle_distance;
  const double expected = std::atan(board_.speed * board_.speed * curvature / 9.81);
  EXPECT_GT(ref_.lean, 0.0);  // towards the centre of a left turn
  EXPECT_NEAR(ref_.lean, std::min(expected, settings_.lean_max), 1e-9);
  cmd_.lean = false;
  Run(0.1);
  EXPECT_EQ(ref_.lean, 0.0);
}

TEST_F(RidePlannerTest, FeetSlippingOnThePadsAreTurnedOutByTheHips) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;
  const int front = settings_.front_pad_left_leg ? 0 : 1;
  // The front foot has turned by -0.1 rad on its pad: the pad reads 0.1 more than psi + hip yaw.
  hip_yaw_ = {0.0, 0.0};
  board_.psi = 0.0;
  board_.phi_f = 0.1;
  board_.phi_b = 0.0;
  Run(10 * settings_.pad_slip_tau);
  const double ar = debug_.rotor_amplitude, ap = debug_.pad_amplitude, c = debug_.offset, sn = std::sin(debug_.phase);
  EXPECT_NEAR(ref_.hip_yaw[front], c + (2 * ap - ar) * sn - 0.1, 1e-3);
  EXPECT_NEAR(ref_.hip_yaw[1 - front], -c - ar * sn, 1e-9);
}

// No command for longer than the operator timeout on a rolling board: it brakes straight ahead to rest, then the
// gait stops.
TEST_F(RidePlannerTest, QuietOperatorBrakesToRestAndStraightensTheSteering) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;
  cmd_.heading_loop = true;
  board_.theta = M_PI / 2 - 0.5;
  Run(2.0);
  ASSERT_GT(debug_.amplitude, 0.1);
  ASSERT_GT(std::fabs(debug_.offset), 0.05);
  const double to_rest = std::max(2 * settings_.amplitude_max / settings_.amplitude_rate,
                                  settings_.offset_max / settings_.offset_rate);
  Run(settings_.operator_timeout + to_rest + 0.1, false);
  EXPECT_LT(debug_.amplitude, -0.1);  // still rolling at 0.5 m/s: braking
  EXPECT_NEAR(debug_.offset, 0.0, 1e-9);
  EXPECT_EQ(ref_.lean, 0.0);
  board_.speed = board_.yd = 0.0;  // at rest
  Run(settings_.amplitude_max / settings_.amplitude_rate + 0.1, false);
  EXPECT_NEAR(debug_.amplitude, 0.0, 1e-9);
  board_.speed = board_.yd = 0.05;  // creeping below the braking threshold: no gait
  Run(1.0, false);
  EXPECT_NEAR(debug_.amplitude, 0.0, 1e-9);
  board_.speed = board_.yd = 0.3;  // pushed into rolling: it brakes again
  Run(1.0, false);
  EXPECT_LT(debug_.amplitude, -0.1);
}

TEST_F(RidePlannerTest, StandOnARollingBoardBrakesToRestFirst) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.5;
  Run(2.0);
  cmd_.mode = operator_command_t::MODE_STAND;
  board_.speed = board_.yd = 0.6;
  Run(2.0);
  EXPECT_LT(debug_.amplitude, -0.1);
  board_.speed = board_.yd = 0.01;
  Run(settings_.amplitude_max / settings_.amplitude_rate + 0.1);
  EXPECT_NEAR(debug_.amplitude, 0.0, 1e-9);
}

TEST_F(RidePlannerTest, AskedForRestAndAtRestTheGaitStops) {
  cmd_.speed_loop = true;
  cmd_.desired_speed = 0.0;
  board_.speed = board_.yd = 0.01;
  Run(2.0);
  EXPECT_NEAR(debug_.amplitude, 0.0, 1e-9);
}

}  // namespace
}  // namespace csb::controller

namespace csb::controller {
namespace {

// With bindings the gait goes faster at speed (frequency_max), but while it brakes (its thrust against the asked
// direction of travel) no faster than brake_frequency_max: a fast braking gait at speed made the rider fall.
TEST_F(RidePlannerTest, BrakingGaitGoesNoFasterThanItsOwnLimit) {
  ControllerConfig config = LoadControllerConfig(CSB_CONTROLLER_CONFIG);
  UseBindings(&config);
  settings_ = config.ride;
  ASSERT_LT(settings_.brake_frequency_max, settings_.frequency_max);
  planner_ = RidePlanner(settings_);
  cmd_.speed_loop = true;
  cmd_.desired_speed = 1.5;  // below the command: thrust along the motion
  board_.speed = board_.yd = 1.0;
  Run(3.0);
  EXPECT_GT(debug_.amplitude, 0.0);
  EXPECT_NEAR(debug_.frequency, settings_.frequency_max, 1e-9);
  cmd_.desired_speed = 0.3;  // above it: the amplitude slews through zero (2 s) to brake
  Run(3.0);
  EXPECT_LT(debug_.amplitude, 0.0);
  EXPECT_NEAR(debug_.frequency, settings_.brake_frequency_max, 1e-9);
  cmd_.desired_speed = -1.5;  // asked backwards and riding backwards, the same thrust drives
  board_.speed = board_.yd = -1.0;
  Run(0.1);
  EXPECT_LT(debug_.amplitude, 0.0);
  EXPECT_NEAR(debug_.frequency, settings_.frequency_max, 1e-9);
  // Braking is decided as for the swing: the kicked board keeps the driving gait's frequency at its speed.
  ASSERT_NO_FATAL_FAILURE(KickBackwardsWhileDriving());
  const double ramp = 0.15 / settings_.frequency_full_speed;
  EXPECT_NEAR(debug_.frequency, settings_.frequency + (settings_.frequency_max - settings_.frequency) * ramp, 1e-9);
}

}  // namespace
}  // namespace csb::controller
