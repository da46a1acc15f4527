#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <csb/geometry.h>
#include <csb/path_planning/corner_rounding.h>
#include <csb/path_planning/planner.h>

namespace csb::path_planning {
namespace {

TEST(RideLimits, PadAngleSetsTheRadiusAtWalkingSpeedAndLeanAtSpeed) {
  RideLimits limits;
  const CurvatureLimit slow = MaxCurvature(limits, 0.4);
  EXPECT_NEAR(slow.curvature, std::tan(0.10) / 0.135, 1e-9);  // eqs. 21-22 with pads at -c, +c
  EXPECT_NE(slow.binding.find("pad"), std::string::npos);
  const CurvatureLimit fast = MaxCurvature(limits, 3.0);
  EXPECT_NEAR(fast.curvature, 9.81 * std::tan(0.25) / 9.0, 1e-9);
  limits.lean = false;
  EXPECT_NEAR(MaxCurvature(limits, 3.0).curvature, 0.5 * 0.8 * 9.81 / 9.0, 1e-9);
}

TEST(CornerRounding, RightAngleBecomesAnArcOfThePreferredRadius) {
  const RoundedPath r = RoundCorners({{0, 0}, {0, 5}, {5, 5}}, 1.0, 2.0, 0.05);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.min_radius, 2.0, 1e-9);
  Path path(static_cast<int>(r.points.size()));
  ASSERT_TRUE(path.Assign(r.points, false));
  double kmax = 0;
  for (int i = 1; i + 1 < path.size(); ++i) kmax = std::max(kmax, std::fabs(path.curvature_at_vertex(i)));
  EXPECT_NEAR(kmax, 0.5, 0.01);
  EXPECT_NEAR(path.length(), 3 + 3 + M_PI, 0.01);  // two 3 m legs and a quarter circle of radius 2
}

TEST(CornerRounding, CornerTooTightForTheBoardIsRefusedByName) {
  const RoundedPath r = RoundCorners({{0, 0}, {0, 1}, {0.5, 1.2}, {0.5, 3}}, 1.35, 1.35, 0.05);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("waypoint 1"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("needs >= 1.35 m"), std::string::npos) << r.error;
  EXPECT_FALSE(RoundCorners({{0, 0}, {0, 3}, {0, 0}}, 1, 1, 0.05).ok);  // a reversal
}

void ExpectRideable(const PlanRequest& q, const PlanResult& r) {
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.min_clearance, q.board_half_width + q.margin);
  EXPECT_LE(r.max_curvature, r.curvature_limit * 1.02);
  EXPECT_NEAR(r.points.front().x, q.start.x, 1e-9);
  EXPECT_LE(std::hypot(r.points.back().x - q.goal.x, r.points.back().y - q.goal.y), 0.1);
  // It leaves along the start heading.
  const double h = std::atan2(r.points[1].y - r.points[0].y, r.points[1].x - r.points[0].x);
  EXPECT_NEAR(WrapAngle(h - q.start_heading), 0.0, 1e-6);
}

TEST(Planner, PassesThePapersTwoObstacles) {
  PlanRequest q;
  q.start = {0, 0};
  q.goal = {0, 8};
  q.obstacles = {{-0.1, 2.5, 0.2}, {0.1, 5.5, 0.2}};
  ExpectRideable(q, PlanPath(q));
}

TEST(Planner, PassesSeededRandomFields) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-1.0, 1.0), y(1.5, 6.0), r(0.15, 0.25);
    PlanRequest q;
    q.goal = {0, 7.5};
    for (int k = 0; k < 5; ++k) q.obstacles.push_back({x(rng), y(rng), r(rng)});
    SCOPED_TRACE(seed);
    ExpectRideable(q, PlanPath(q));
  }
}

TEST(Planner, GoalInsideARingIsRefusedWithTheClearance) {
  PlanRequest q;
  q.goal = {0, 6};
  for (int k = 0; k < 40; ++k)
    q.obstacles.push_back({1.5 * std::cos(2 * M_PI * k / 40), 6 + 1.5 * std::sin(2 * M_PI * k / 40), 0.15});
  const PlanResult r = PlanPath(q);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no route"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("keeps 0.21 m"), std::string::npos) << r.error;
}

TEST(Planner, GoalBehindTheStartTooCloseToTurnIsRefusedWithTheRadius) {
  PlanRequest q;
  // Behind the start in a corridor closed ahead: 1.18 m of free width leaves no room for a U-turn of radius
  // 1.35 m, and the board cannot back out.
  q.goal = {0.3, -0.5};
  for (int k = -8; k <= 15; ++k) q.obstacles.push_back({-0.9, 0.2 * k, 0.1}), q.obstacles.push_back({0.9, 0.2 * k, 0.1});
  for (int k = -4; k <= 4; ++k) q.obstacles.push_back({0.2 * k, 3.0, 0.1});
  const PlanResult r = PlanPath(q);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("none with turns of radius >= 1.35 m"), std::string::npos) << r.error;
}

TEST(Planner, GoalOnAnObstacleIsRefused) {
  PlanRequest q;
  q.goal = {0, 5};
  q.obstacles = {{0.1, 5, 0.2}};
  const PlanResult r = PlanPath(q);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("goal"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace csb::path_planning
