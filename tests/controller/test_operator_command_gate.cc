// Which operator commands the controller takes: malformed, out-of-range, stale and reordered ones are refused with
// their reason; well-formed current ones are taken.
#include "csb/controller/operator_command_gate.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace csb::controller {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTimeout = 0.5;  // s, the shipped ride.operator_timeout

operator_command_t Ride(int64_t utime) {
  operator_command_t c{};
  c.utime = utime;
  c.mode = operator_command_t::MODE_RIDE;
  c.speed_loop = c.heading_loop = true;
  c.desired_speed = 0.5;
  c.desired_heading = M_PI / 2;
  return c;
}

OperatorVerdict Content(const operator_command_t& c) { return CheckOperatorContent(c, OperatorLimits{}); }

TEST(OperatorContent, WellFormedCommandsAreTaken) {
  EXPECT_EQ(Content(Ride(0)), OperatorVerdict::kAccepted);
  operator_command_t path = Ride(0);
  path.num_path_points = 2;
  path.path_x = {0.0, 0.3};
  path.path_y = {1.0, 2.0};
  EXPECT_EQ(Content(path), OperatorVerdict::kAccepted);
}

TEST(OperatorContent, UnknownModesAreRefused) {
  for (int8_t mode : {int8_t{-1}, int8_t{4}, int8_t{127}}) {
    operator_command_t c = Ride(0);
    c.mode = mode;
    EXPECT_EQ(Content(c), OperatorVerdict::kUnknownMode) << int{mode};
  }
}

TEST(OperatorContent, NonFiniteNumbersAreRefused) {
  double operator_command_t::*fields[] = {&operator_command_t::desired_speed, &operator_command_t::desired_heading,
                                          &operator_command_t::desired_heading_rate,
                                          &operator_command_t::desired_lateral,
                                          &operator_command_t::desired_lateral_rate};
  for (auto field : fields) {
    for (double bad : {kNaN, std::numeric_limits<double>::infinity()}) {
      operator_command_t c = Ride(0);
      c.*field = bad;
      EXPECT_EQ(Content(c), OperatorVerdict::kNonFinite);
    }
  }
  operator_command_t c = Ride(0);
  c.num_path_points = 1;
  c.path_x = {kNaN};
  c.path_y = {0.0};
  EXPECT_EQ(Content(c), OperatorVerdict::kNonFinite);
}

TEST(OperatorContent, AbsurdValuesAreRefused) {
  operator_command_t c = Ride(0);
  c.desired_speed = 1.6;
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
  c.desired_speed = -1.6;
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
  c = Ride(0);
  c.desired_heading = 1e300;
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
  c = Ride(0);
  c.desired_heading_rate = -50;
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
  c = Ride(0);
  c.desired_lateral = 1e9;
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
  c = Ride(0);
  c.desired_lateral_rate = 100;
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
  c = Ride(0);
  c.num_path_points = 1;
  c.path_x = {0.0};
  c.path_y = {1e12};
  EXPECT_EQ(Content(c), OperatorVerdict::kOutOfRange);
}

TEST(OperatorContent, LargestSpeedAndALongCircleAreTaken) {
  operator_command_t c = Ride(0);
  c.desired_speed = 1.5;
  c.desired_heading = 0.2 * 3600 + M_PI / 2;  // an hour of the circle scenario
  EXPECT_EQ(Content(c), OperatorVerdict::kAccepted);
}

TEST(OperatorContent, PathArraysMustMatchTheirCount) {
  operator_command_t c = Ride(0);
  c.num_path_points = 3;
  c.path_x = {0, 1, 2};
  c.path_y = {0, 1};
  EXPECT_EQ(Content(c), OperatorVerdict::kInconsistentPath);
  c.num_path_points = -1;
  c.path_x.clear();
  c.path_y.clear();
  EXPECT_EQ(Content(c), OperatorVerdict::kInconsistentPath);
  c.num_path_points = 20000;  // beyond the limit even with matching arrays
  c.path_x.assign(20000, 0.0);
  c.path_y.assign(20000, 0.0);
  EXPECT_EQ(Content(c), OperatorVerdict::kInconsistentPath);
}

TEST(OperatorCommandGate, BeforeTheFirstStateACommandWaitsForTheClock) {
  OperatorCommandGate gate(kTimeout);
  EXPECT_EQ(gate.Check(Ride(0)), OperatorVerdict::kNoClockYet);
  operator_command_t bad = Ride(0);
  bad.desired_speed = kNaN;
  EXPECT_EQ(gate.Check(bad), OperatorVerdict::kNonFinite);  // content is judged at once
  EXPECT_FALSE(gate.Expired());
}

TEST(OperatorCommandGate, CommandsStampedOutsideTheTimeoutAreRefused) {
  OperatorCommandGate gate(kTimeout);
  gate.OnStateTime(10'000'000);
  EXPECT_EQ(gate.Check(Ride(10'000'000 - 500'001)), OperatorVerdict::kStale);
  EXPECT_EQ(gate.Check(Ride(10'000'000 + 500'001)), OperatorVerdict::kFromTheFuture);
  EXPECT_EQ(gate.Check(Ride(std::numeric_limits<int64_t>::min())), OperatorVerdict::kStale);
  EXPECT_EQ(gate.Check(Ride(std::numeric_limits<int64_t>::max())), OperatorVerdict::kFromTheFuture);
  EXPECT_EQ(gate.Check(Ride(10'000'000 - 400'000)), OperatorVerdict::kAccepted);
}

TEST(OperatorCommandGate, OlderThanTheLastCommandTakenIsRefused) {
  OperatorCommandGate gate(kTimeout);
  gate.OnStateTime(5'000'000);
  EXPECT_EQ(gate.Check(Ride(5'000'000)), OperatorVerdict::kAccepted);
  EXPECT_EQ(gate.Check(Ride(4'980'000)), OperatorVerdict::kOutOfOrder);
  EXPECT_EQ(gate.Check(Ride(5'000'000)), OperatorVerdict::kAccepted);  // a repeat changes nothing
  EXPECT_EQ(gate.Check(Ride(5'020'000)), OperatorVerdict::kAccepted);
}

TEST(OperatorCommandGate, TheLastCommandExpiresAfterTheTimeoutOfStateTime) {
  OperatorCommandGate gate(kTimeout);
  gate.OnStateTime(1'000'000);
  ASSERT_EQ(gate.Check(Ride(1'000'000)), OperatorVerdict::kAccepted);
  gate.OnStateTime(1'500'000);
  EXPECT_FALSE(gate.Expired());
  gate.OnStateTime(1'500'001);
  EXPECT_TRUE(gate.Expired());
  ASSERT_EQ(gate.Check(Ride(1'500'001)), OperatorVerdict::kAccepted);
  EXPECT_FALSE(gate.Expired());
}

// The ride planner rides only on a fresh command: younger than the timeout on the state's clock, none before the
// first command taken, and not at the timeout itself (where Expired is not yet true either).
TEST(OperatorCommandGate, ACommandIsFreshUntilTheTimeout) {
  OperatorCommandGate gate(kTimeout);
  gate.OnStateTime(1'000'000);
  EXPECT_FALSE(gate.CommandFresh());
  ASSERT_EQ(gate.Check(Ride(1'000'000)), OperatorVerdict::kAccepted);
  EXPECT_TRUE(gate.CommandFresh());
  gate.OnStateTime(1'499'999);
  EXPECT_TRUE(gate.CommandFresh());
  gate.OnStateTime(1'500'000);
  EXPECT_FALSE(gate.CommandFresh());
  gate.OnStateTime(1'600'000);
  EXPECT_FALSE(gate.CommandFresh());
  ASSERT_EQ(gate.Check(Ride(1'600'000)), OperatorVerdict::kAccepted);
  EXPECT_TRUE(gate.CommandFresh());
}

}  // namespace
}  // namespace csb::controller
