#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <csb/path_planning/path.h>

namespace csb::path_planning {
namespace {

// A figure-eight of two circles of radius r touching at the origin, ridden from the origin: the right circle
// counter-clockwise... sampled every `step` of angle.
std::vector<Point2> FigureEight(double r, int n_per_circle) {
  std::vector<Point2> pts;
  for (int k = 0; k <= n_per_circle; ++k) {  // left circle (centre (-r, 0)), counter-clockwise from the origin
    const double a = 2 * M_PI * k / n_per_circle;
    pts.push_back({-r + r * std::cos(a), r * std::sin(a)});
  }
  for (int k = 1; k <= n_per_circle; ++k) {  // right circle (centre (r, 0)), clockwise from the origin
    const double a = M_PI - 2 * M_PI * k / n_per_circle;
    pts.push_back({r + r * std::cos(a), r * std::sin(a)});
  }
  return pts;
}

TEST(Path, StraightLineAlongXGivesSignedCrossTrackAndArcLength) {
  Path path(10);
  ASSERT_TRUE(path.Assign(std::vector<Point2>{{0, 0}, {2, 0}, {4, 0}}, false));
  EXPECT_DOUBLE_EQ(path.length(), 4.0);
  const PathPoint left = path.Project(1.5, 0.3, -1, 0, 0);
  EXPECT_NEAR(left.s, 1.5, 1e-12);
  EXPECT_NEAR(left.cross_track, 0.3, 1e-12);  // left of travel along +x
  EXPECT_NEAR(left.heading, 0.0, 1e-12);
  EXPECT_NEAR(path.Project(3.0, -0.2, -1, 0, 0).cross_track, -0.2, 1e-12);
  // Past the end the arc length runs on: 0.5 m beyond.
  EXPECT_NEAR(path.Project(4.5, 0.1, 3.9, 1, 1).s, 4.5, 1e-12);
}

TEST(Path, CircleHasItsCurvatureAndTangent) {
  std::vector<Point2> pts;
  for (int k = 0; k < 200; ++k) pts.push_back({1.5 * std::cos(2 * M_PI * k / 200), 1.5 * std::sin(2 * M_PI * k / 200)});
  Path path(300);
  ASSERT_TRUE(path.Assign(pts, true));
  EXPECT_NEAR(path.length(), 2 * M_PI * 1.5, 1e-3);
  const PathPoint p = path.Project(0.0, 1.4, -1, 0, 0);  // inside the circle at the top: left of travel
  EXPECT_NEAR(p.curvature, 1 / 1.5, 1e-3);
  EXPECT_NEAR(p.heading, M_PI, 1e-2);
  EXPECT_NEAR(p.cross_track, 0.1, 1e-3);
  // The window wraps past the start of a closed path.
  const PathPoint q = path.Project(1.5, -0.01, path.length() - 0.05, 0.2, 0.2);
  EXPECT_GT(q.s, path.length() - 0.2);
}

TEST(Path, FigureEightIsFollowedThroughItsCrossingByTheWindow) {
  const std::vector<Point2> pts = FigureEight(1.5, 300);
  Path path(1000);
  ASSERT_TRUE(path.Assign(pts, false));
  const double half = path.length() / 2;
  // 0.3 m past the crossing the two branches are 6 cm apart: the window around the progress made picks the
  // branch being ridden.
  const PathPoint second = path.Project(0.0, 0.3, half + 0.28, 0.5, 1.0);
  EXPECT_NEAR(second.s, half + 0.3, 0.02);
  EXPECT_NEAR(second.curvature, -1 / 1.5, 1e-3);  // the right circle is ridden clockwise
  EXPECT_NEAR(second.cross_track, 0.03, 0.01);    // left of the clockwise branch
  const PathPoint first = path.Project(0.0, 0.3, 0.28, 0.5, 1.0);
  EXPECT_NEAR(first.s, 0.3, 0.02);
  EXPECT_NEAR(first.curvature, 1 / 1.5, 1e-3);
  EXPECT_NEAR(first.cross_track, -0.03, 0.01);
}

TEST(Path, RefusesTooFewPointsNonFiniteAndOverCapacity) {
  Path path(3);
  EXPECT_FALSE(path.Assign(std::vector<Point2>{{0, 0}}, false));
  EXPECT_FALSE(path.Assign(std::vector<Point2>{{0, 0}, {0, 0.0001}}, false));  // one distinct point
  EXPECT_FALSE(path.Assign(std::vector<Point2>{{0, 0}, {NAN, 1}}, false));
  const double x[5] = {0, 1, 2, 3, 4}, y[5] = {0, 0, 0, 0, 0};
  EXPECT_FALSE(path.Assign(x, y, 5, false));
  EXPECT_TRUE(path.empty());
  EXPECT_TRUE(path.Assign(x, y, 3, false));
}

}  // namespace
}  // namespace csb::path_planning
