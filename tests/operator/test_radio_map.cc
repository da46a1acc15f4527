// The radio map on its own: each switch position, the sticks' deadband and limits, the speed ramp and braking,
// the heading integration, the course held with the turn stick centred, and every way the link can fail (which
// must stop and stand, and not ride off again).
#include "radio_map.h"

#include <cmath>

#include <gtest/gtest.h>

#include "csb/controller/operator_command_gate.h"

namespace csb::operator_radio {
namespace {

constexpr int64_t kUtime = 123456789;

class RadioMapTest : public ::testing::Test {
 protected:
  RadioMapTest() {
    reading_.signal_good = true;
    reading_.channel.fill(0.0);
    reading_.channel[8] = 1.0;
  }
  operator_command_t Update(double dt = 0.02) { return map_.Update(&reading_, board_, dt, kUtime); }
  // Ride after arming: the switch at stand, then at ride.
  operator_command_t StartRiding() {
    Set(config_.channels.mode, 0.0);
    Update();
    Set(config_.channels.mode, 1.0);
    return Update();
  }
  void Set(int channel, double value) { reading_.channel[channel] = value; }
  // Rides for `seconds` in 20 ms updates; returns the last command.
  operator_command_t RideFor(double seconds) {
    operator_command_t c{};
    for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.02)); ++i) c = Update();
    return c;
  }

  RadioMapConfig config_;  // the documented defaults (the shipped YAML's values)
  RadioMap map_{config_};
  RadioReading reading_;
  std::optional<BoardPose> board_ = BoardPose{2.0, -3.0, 1.2};
};

TEST_F(RadioMapTest, TheThreePositionSwitchSelectsDampingStandAndRide) {
  Set(config_.channels.mode, -1.0);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_DAMPING);
  Set(config_.channels.mode, -0.6);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_DAMPING);
  Set(config_.channels.mode, -0.4);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
  Set(config_.channels.mode, 0.0);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
  Set(config_.channels.mode, 0.4);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
  Set(config_.channels.mode, 1.0);
  const operator_command_t ride = Update();
  EXPECT_EQ(ride.mode, +operator_command_t::MODE_RIDE);
  EXPECT_TRUE(ride.speed_loop);
  EXPECT_TRUE(ride.heading_loop);
  EXPECT_FALSE(ride.lateral_loop);
  EXPECT_EQ(ride.utime, kUtime);
  Set(config_.channels.mode, 0.0);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
}

TEST_F(RadioMapTest, RideNeedsTheSwitchSeenOutOfRideFirst) {
  Set(config_.channels.mode, 1.0);  // the switch already at ride when the operator starts
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(map_.fault(), RadioFault::kRideNotArmed);
  EXPECT_EQ(map_.counters().refused_rides, 1u);
  EXPECT_EQ(StartRiding().mode, +operator_command_t::MODE_RIDE);
  EXPECT_EQ(map_.fault(), RadioFault::kNone);
}

TEST_F(RadioMapTest, RideNeedsABoardHeading) {
  board_.reset();
  EXPECT_EQ(StartRiding().mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(map_.fault(), RadioFault::kNoBoardHeading);
  board_ = BoardPose{0.0, 0.0, 0.3};
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_RIDE);
}

TEST_F(RadioMapTest, TheSpeedStickRampsToItsLimitAndTheKnobSetsTheLimit) {
  StartRiding();
  Set(config_.channels.speed, 1.0);
  Set(config_.channels.speed_limit, 0.0);  // knob centred: halfway between 0.2 and 1.0
  EXPECT_NEAR(RideFor(1.0).desired_speed, 0.25, 1e-9) << "1 s at 0.25 m/s^2";
  EXPECT_NEAR(RideFor(10.0).desired_speed, 0.6, 1e-9) << "held at the knob's limit";
  Set(config_.channels.speed_limit, 1.0);
  EXPECT_NEAR(RideFor(10.0).desired_speed, config_.speed_limit_max, 1e-9);
  Set(config_.channels.speed_limit, -1.0);
  EXPECT_NEAR(Update().desired_speed, config_.speed_limit_min, 1e-9) << "the knob down takes effect at once";
  Set(config_.channels.speed_limit, 0.0);
  Set(config_.channels.speed, 0.5);  // half stick past the deadband: (0.5 - 0.05) / 0.95 of the limit
  EXPECT_NEAR(RideFor(10.0).desired_speed, 0.6 * 0.45 / 0.95, 1e-9);
}

TEST_F(RadioMapTest, PullingTheStickBackBrakesFasterThanLettingGo) {
  StartRiding();
  Set(config_.channels.speed, 1.0);
  Set(config_.channels.speed_limit, 1.0);
  RideFor(4.0);
  ASSERT_NEAR(map_.desired_speed(), 1.0, 1e-9);
  Set(config_.channels.speed, 0.0);  // let go: coasts down at the acceleration rate
  EXPECT_NEAR(RideFor(0.4).desired_speed, 1.0 - 0.4 * config_.acceleration, 1e-9);
  Set(config_.channels.speed, -1.0);  // pulled back: brakes at 1 m/s^2
  EXPECT_NEAR(RideFor(0.4).desired_speed, 0.9 - 0.4 * config_.braking, 1e-9);
  EXPECT_EQ(RideFor(2.0).desired_speed, 0.0) << "never negative: the board does not ride backwards";
}

TEST_F(RadioMapTest, TheDeadbandHoldsSmallStickReadingsAtZero) {
  EXPECT_EQ(RadioMap::ApplyDeadband(0.049, 0.05), 0.0);
  EXPECT_EQ(RadioMap::ApplyDeadband(-0.05, 0.05), 0.0);
  EXPECT_NEAR(RadioMap::ApplyDeadband(0.525, 0.05), 0.5, 1e-12);
  EXPECT_NEAR(RadioMap::ApplyDeadband(-1.0, 0.05), -1.0, 1e-12);
  EXPECT_NEAR(RadioMap::ApplyDeadband(1.3, 0.05), 1.0, 1e-12) << "a stick past its end is its end";
  StartRiding();
  Set(config_.channels.speed, 0.04);
  Set(config_.channels.heading_rate, -0.04);
  const operator_command_t c = RideFor(2.0);
  EXPECT_EQ(c.desired_speed, 0.0);
  EXPECT_EQ(c.desired_heading_rate, 0.0);
  EXPECT_EQ(c.desired_heading, 1.2) << "a centred stick holds the heading the ride began with";
}

TEST_F(RadioMapTest, TheTurnStickIntegratesTheHeadingRightTurnsRight) {
  StartRiding();
  Set(config_.channels.heading_rate, 1.0);
  const operator_command_t c = RideFor(1.0);
  EXPECT_NEAR(c.desired_heading_rate, -config_.heading_rate_max, 1e-12);
  EXPECT_NEAR(c.desired_heading, 1.2 - config_.heading_rate_max * 1.0, 1e-9);
  Set(config_.channels.heading_rate, -1.0);
  EXPECT_NEAR(RideFor(2.0).desired_heading, 1.2 + config_.heading_rate_max * 1.0, 1e-9);
}

TEST_F(RadioMapTest, TheLeanSwitchTurnsLeanOnAndOff) {
  StartRiding();
  Set(config_.channels.lean, 1.0);
  EXPECT_TRUE(Update().lean);
  Set(config_.channels.lean, -1.0);
  EXPECT_FALSE(Update().lean);
}

TEST_F(RadioMapTest, LosingTheRadioStopsAndStandsAndRidingNeedsTheSwitchAgain) {
  StartRiding();
  Set(config_.channels.speed, 1.0);
  RideFor(2.0);
  ASSERT_GT(map_.desired_speed(), 0.4);
  reading_.signal_good = false;
  const operator_command_t lost = Update();
  EXPECT_EQ(lost.mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(lost.desired_speed, 0.0);
  EXPECT_EQ(map_.fault(), RadioFault::kSignalLost);
  Update();
  EXPECT_EQ(map_.counters().signal_losses, 1u) << "one loss, however long it lasts";
  reading_.signal_good = true;  // back, with the switch still at ride
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(map_.fault(), RadioFault::kRideNotArmed);
  const operator_command_t again = StartRiding();
  EXPECT_EQ(again.mode, +operator_command_t::MODE_RIDE);
  EXPECT_LT(again.desired_speed, 0.01) << "the speed ramps from rest again";
}

TEST_F(RadioMapTest, ASilentRobotOrANonFiniteChannelStands) {
  StartRiding();
  EXPECT_EQ(map_.Update(nullptr, board_, 0.02, kUtime).mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(map_.fault(), RadioFault::kRobotSilent);
  EXPECT_EQ(map_.counters().robot_silences, 1u);
  StartRiding();
  Set(config_.channels.speed, std::nan(""));
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(map_.fault(), RadioFault::kNonFiniteChannel);
  EXPECT_EQ(map_.counters().non_finite_readings, 1u);
  Set(config_.channels.speed, 0.0);
  Set(config_.channels.mode, -1.0);  // a NaN anywhere, even an unused channel, distrusts the whole reading
  Set(12, INFINITY);
  EXPECT_EQ(Update().mode, +operator_command_t::MODE_STAND);
}

TEST_F(RadioMapTest, AStalledUpdateDoesNotJumpTheSpeedOrHeading) {
  StartRiding();
  Set(config_.channels.speed, 1.0);
  Set(config_.channels.heading_rate, 1.0);
  const operator_command_t c = map_.Update(&reading_, board_, 5.0, kUtime);  // five seconds late
  EXPECT_LE(c.desired_speed, 0.1 * config_.acceleration + 1e-12);
  EXPECT_GE(c.desired_heading, 1.2 - 0.1 * config_.heading_rate_max - 1e-12);
}

// The held course: with the turn stick centred a straight path from where the board was when the stick centred,
// along the desired heading, far ahead; unchanged while the board rides along it (a changed path restarts the
// controller's progress on it).
void ExpectCourse(const operator_command_t& c, double x, double y, double heading) {
  ASSERT_EQ(c.num_path_points, 2);
  ASSERT_EQ(c.path_x.size(), 2u);
  ASSERT_EQ(c.path_y.size(), 2u);
  EXPECT_FALSE(c.path_closed);
  EXPECT_DOUBLE_EQ(c.path_x[0], x);
  EXPECT_DOUBLE_EQ(c.path_y[0], y);
  const double dx = c.path_x[1] - x, dy = c.path_y[1] - y;
  EXPECT_NEAR(std::hypot(dx, dy), kHeldCourseLength, 1e-6);
  EXPECT_NEAR(std::atan2(dy, dx), heading, 1e-12);
}

TEST_F(RadioMapTest, ACentredTurnStickHoldsAStraightCourseThroughTheBoard) {
  ExpectCourse(StartRiding(), 2.0, -3.0, 1.2);
  Set(config_.channels.speed, 1.0);
  board_ = BoardPose{2.3, -2.5, 1.25};  // the board has moved on and rocks with the gait
  const operator_command_t c = RideFor(1.0);
  ExpectCourse(c, 2.0, -3.0, 1.2);
  EXPECT_TRUE(c.heading_loop);
  EXPECT_EQ(c.desired_heading, 1.2);
  EXPECT_GT(c.desired_speed, 0.2);
}

TEST_F(RadioMapTest, TurningDropsTheCourseAndCentringLaysANewOneWhereTheBoardIs) {
  StartRiding();
  Set(config_.channels.heading_rate, -1.0);  // left
  const operator_command_t turning = RideFor(1.0);
  EXPECT_EQ(turning.num_path_points, 0) << "a turn is the heading loop's";
  EXPECT_TRUE(turning.path_x.empty());
  EXPECT_NEAR(turning.desired_heading, 1.2 + config_.heading_rate_max, 1e-9);
  Set(config_.channels.heading_rate, 0.0);
  board_ = BoardPose{1.7, -2.6, 1.5};
  ExpectCourse(Update(), 1.7, -2.6, 1.2 + config_.heading_rate_max);
  Set(config_.channels.heading_rate, 0.02);  // inside the deadband: still centred
  ExpectCourse(Update(), 1.7, -2.6, 1.2 + config_.heading_rate_max);
}

TEST_F(RadioMapTest, StandingDropsTheCourseAndTheNextRideLaysItAgain) {
  StartRiding();
  board_ = BoardPose{4.0, 1.0, -0.5};
  Set(config_.channels.mode, 0.0);
  const operator_command_t stand = Update();
  EXPECT_EQ(stand.mode, +operator_command_t::MODE_STAND);
  EXPECT_EQ(stand.num_path_points, 0);
  Set(config_.channels.mode, 1.0);
  ExpectCourse(Update(), 4.0, 1.0, -0.5);
}

// Half-way along its course the board gets the same line moved on to start where the board is along it: the end,
// where the controller would stop the board, stays at least half a course ahead.
TEST_F(RadioMapTest, TheCourseMovesOnAlongItselfOnceTheBoardIsHalfWay) {
  ExpectCourse(StartRiding(), 2.0, -3.0, 1.2);
  const double along = 0.6 * kHeldCourseLength, beside = 0.05;  // m, and a little off the line to the left
  board_ = BoardPose{2.0 + along * std::cos(1.2) - beside * std::sin(1.2),
                     -3.0 + along * std::sin(1.2) + beside * std::cos(1.2), 1.2};
  const operator_command_t c = Update();
  ExpectCourse(c, 2.0 + along * std::cos(1.2), -3.0 + along * std::sin(1.2), 1.2);
  board_->x += 1.0;
  ExpectCourse(Update(), 2.0 + along * std::cos(1.2), -3.0 + along * std::sin(1.2), 1.2);
}

// Every command with a held course passes the controller's own content check (its limit on path coordinates is
// 10 km from the origin): a course laid anywhere a ride goes, in any direction.
TEST_F(RadioMapTest, HeldCoursesPassTheControllersOperatorGate) {
  for (const BoardPose& pose : {BoardPose{0.0, 0.01, M_PI / 2}, BoardPose{0.01, 0.0, 0.0}, BoardPose{-0.01, 0.0, M_PI},
                                BoardPose{2.0, -3.0, 1.2}, BoardPose{-5000.0, 8000.0, 2.0}}) {
    RadioMap map(config_);
    Set(config_.channels.mode, 0.0);
    map.Update(&reading_, pose, 0.02, kUtime);
    Set(config_.channels.mode, 1.0);
    const operator_command_t c = map.Update(&reading_, pose, 0.02, kUtime);
    ASSERT_EQ(c.num_path_points, 2);
    EXPECT_EQ(controller::CheckOperatorContent(c, controller::OperatorLimits{}), controller::OperatorVerdict::kAccepted)
        << "course from (" << pose.x << ", " << pose.y << ") along " << pose.heading << " to (" << c.path_x[1] << ", "
        << c.path_y[1] << ")";
  }
}

TEST_F(RadioMapTest, WithoutTheCourseHoldACentredStickHoldsTheHeadingAlone) {
  RadioMapConfig heading_only = config_;
  heading_only.hold_course = false;
  RadioMap map(heading_only);
  Set(config_.channels.mode, 0.0);
  map.Update(&reading_, board_, 0.02, kUtime);
  Set(config_.channels.mode, 1.0);
  const operator_command_t c = map.Update(&reading_, board_, 0.02, kUtime);
  EXPECT_EQ(c.mode, +operator_command_t::MODE_RIDE);
  EXPECT_EQ(c.num_path_points, 0);
  EXPECT_EQ(c.desired_heading, 1.2);
}

}  // namespace
}  // namespace csb::operator_radio
