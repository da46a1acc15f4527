#include "teleop_keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csb/controller/operator_command_gate.h"
#include "status_line.h"

namespace csb::teleop {
namespace {

BoardPose Pose(double heading, double x = 0.0, double y = 0.0) { return BoardPose{x, y, heading}; }

std::optional<Key> FeedAll(KeyDecoder* d, const std::string& bytes) {
  std::optional<Key> last;
  for (char c : bytes) {
    if (auto k = d->Feed(static_cast<uint8_t>(c))) last = k;
  }
  return last;
}

TEST(TeleopKeys, ArrowsAndWasdDecodeToTheSameKeys) {
  KeyDecoder d;
  EXPECT_EQ(FeedAll(&d, "\x1b[A"), Key::kFaster);
  EXPECT_EQ(FeedAll(&d, "\x1b[B"), Key::kSlower);
  EXPECT_EQ(FeedAll(&d, "\x1b[C"), Key::kRight);
  EXPECT_EQ(FeedAll(&d, "\x1b[D"), Key::kLeft);
  EXPECT_EQ(FeedAll(&d, "w"), Key::kFaster);
  EXPECT_EQ(FeedAll(&d, "S"), Key::kSlower);
  EXPECT_EQ(FeedAll(&d, "a"), Key::kLeft);
  EXPECT_EQ(FeedAll(&d, "d"), Key::kRight);
  EXPECT_EQ(FeedAll(&d, " "), Key::kStop);
  EXPECT_EQ(FeedAll(&d, "\x03"), Key::kQuit);
  EXPECT_FALSE(FeedAll(&d, "\x1b[Z")) << "an unknown sequence is nothing";
  EXPECT_FALSE(FeedAll(&d, "x"));
  EXPECT_EQ(FeedAll(&d, "\x1b[A"), Key::kFaster) << "and leaves the decoder ready";
}

TEST(TeleopKeys, KeysStepSpeedAndTurnWithinTheirLimits) {
  TeleopState t;
  for (int i = 0; i < 3; ++i) t.Apply(Key::kFaster);
  EXPECT_EQ(t.speed(), 0.15);
  for (int i = 0; i < 40; ++i) t.Apply(Key::kFaster);
  EXPECT_EQ(t.speed(), 1.0);
  t.Apply(Key::kStop);
  t.Apply(Key::kSlower);
  EXPECT_EQ(t.speed(), 0.0) << "never backwards";
  for (int i = 0; i < 20; ++i) t.Apply(Key::kRight);
  EXPECT_EQ(t.heading_rate(), -0.4);
  t.Apply(Key::kStop);
  EXPECT_EQ(t.heading_rate(), 0.0);
}

TEST(TeleopKeys, ARideStartsFromTheBoardHeadingAndTurnsIt) {
  TeleopState t;
  EXPECT_EQ(t.Command(1, 0.02, Pose(0.7)).mode, +operator_command_t::MODE_STAND) << "stands until told";
  t.Apply(Key::kRide);
  EXPECT_EQ(t.Command(1, 0.02, std::nullopt).mode, +operator_command_t::MODE_STAND) << "no board heading yet";
  t.Apply(Key::kFaster);
  t.Apply(Key::kLeft);
  operator_command_t c = t.Command(7, 0.0, Pose(0.7));
  EXPECT_EQ(c.mode, +operator_command_t::MODE_RIDE);
  EXPECT_EQ(c.utime, 7);
  EXPECT_EQ(c.desired_heading, 0.7);
  EXPECT_EQ(c.desired_speed, 0.05);
  EXPECT_TRUE(c.speed_loop && c.heading_loop && c.lean);
  c = t.Command(8, 1.0 / 20, Pose(0.9));
  EXPECT_NEAR(c.desired_heading, 0.7 + 0.05 / 20, 1e-12) << "integrated, not re-read from the board";
  t.Apply(Key::kLean);
  EXPECT_FALSE(t.Command(9, 0.02, Pose(0.9)).lean);
  EXPECT_FALSE(t.Apply(Key::kQuit));
  EXPECT_EQ(t.Command(10, 0.02, Pose(0.9)).mode, +operator_command_t::MODE_STAND) << "quitting stands";
}

// With no turn the teleop holds a straight course as the radio does: a two-point path from where the board was when
// the turn ended (or the ride began), along the desired heading, resent unchanged; a turn drops it, the next centring
// lays a new one, a stand drops it; --heading-only rides on the heading alone.
TEST(TeleopKeys, NoTurnHoldsAStraightCourseThroughTheBoard) {
  TeleopState t;
  t.Apply(Key::kRide);
  t.Apply(Key::kFaster);
  operator_command_t c = t.Command(1, 0.02, Pose(0.5, 1.0, -2.0));
  ASSERT_EQ(c.num_path_points, 2);
  EXPECT_FALSE(c.path_closed);
  EXPECT_EQ(c.path_x[0], 1.0);
  EXPECT_EQ(c.path_y[0], -2.0);
  EXPECT_NEAR(std::atan2(c.path_y[1] - c.path_y[0], c.path_x[1] - c.path_x[0]), 0.5, 1e-12);
  EXPECT_NEAR(std::hypot(c.path_x[1] - c.path_x[0], c.path_y[1] - c.path_y[0]), kHeldCourseLength, 1e-6);
  EXPECT_TRUE(c.heading_loop && c.speed_loop) << "the heading loop still carries the desired heading";
  const operator_command_t later = t.Command(2, 0.02, Pose(0.52, 1.4, -1.7));
  ASSERT_EQ(later.num_path_points, 2);
  EXPECT_EQ(later.path_x, c.path_x) << "resent unchanged: the follower's progress carries on";
  EXPECT_EQ(later.path_y, c.path_y);

  t.Apply(Key::kLeft);
  c = t.Command(3, 0.02, Pose(0.52, 1.5, -1.6));
  EXPECT_EQ(c.num_path_points, 0) << "a turn is the heading loop's";
  for (int k = 0; k < 50; ++k) c = t.Command(4 + k, 0.02, Pose(0.55, 1.6, -1.5));  // 1 s at 0.05 rad/s
  t.Apply(Key::kRight);  // back to no turn
  c = t.Command(60, 0.02, Pose(0.55, 2.0, -1.0));
  ASSERT_EQ(c.num_path_points, 2);
  EXPECT_EQ(c.path_x[0], 2.0) << "laid anew where the board is";
  EXPECT_EQ(c.path_y[0], -1.0);
  EXPECT_NEAR(std::atan2(c.path_y[1] - c.path_y[0], c.path_x[1] - c.path_x[0]), c.desired_heading, 1e-12);
  EXPECT_NEAR(c.desired_heading, 0.5 + 0.05 * (0.02 * 51), 1e-9);

  t.Apply(Key::kStand);
  EXPECT_EQ(t.Command(61, 0.02, Pose(0.55, 2.1, -0.9)).num_path_points, 0);
  t.Apply(Key::kRide);
  c = t.Command(62, 0.02, Pose(M_PI / 2, 3.0, 0.5));  // north, just beside the origin
  ASSERT_EQ(c.num_path_points, 2);
  EXPECT_EQ(c.path_x[0], 3.0) << "a new ride, a new course";

  EXPECT_EQ(controller::CheckOperatorContent(c, controller::OperatorLimits{}), controller::OperatorVerdict::kAccepted)
      << "the controller takes the held course";

  TeleopSettings heading_only;
  heading_only.hold_course = false;
  TeleopState h(heading_only);
  h.Apply(Key::kRide);
  EXPECT_EQ(h.Command(1, 0.02, Pose(0.5, 1.0, -2.0)).num_path_points, 0);
}

TEST(TeleopStatusLine, ShowsTheCommandTheBoardEachProcessAndItsFaults) {
  TeleopState t;
  t.Apply(Key::kRide);
  StatusBoard board;
  process_status_t controller{};
  controller.process = "controller";
  controller.state = process_status_t::STATE_OK;
  controller.detail = "ride";
  board.OnStatus(controller, 1000);
  board_state_t b{};
  b.speed = 0.42;
  b.theta = M_PI / 2;
  board.OnBoard(b);
  std::string line = board.Line(t, 2000);
  EXPECT_NE(line.find("RIDE 0.00 m/s"), std::string::npos) << line;
  EXPECT_NE(line.find("board 0.42 m/s heading 90.0 deg"), std::string::npos) << line;
  EXPECT_NE(line.find("controller ok (ride)"), std::string::npos) << line;
  EXPECT_NE(line.find("estimator -"), std::string::npos) << line;
  EXPECT_NE(line.find("faults: none"), std::string::npos) << line;
  controller.state = process_status_t::STATE_FAULT;
  controller.detail = "tilt";
  board.OnStatus(controller, 3000);
  EXPECT_NE(board.Line(t, 4000).find("faults: controller: tilt"), std::string::npos);
  EXPECT_NE(board.Line(t, 3000 + 1500000).find("controller silent"), std::string::npos);
}

}  // namespace
}  // namespace csb::teleop
