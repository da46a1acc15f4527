// csb/geometry.h: the skew matrix, the one angle convention of the stack and the gravity constant.
#include <csb/geometry.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace csb {
namespace {

TEST(Geometry, SkewIsTheCrossProduct) {
  const Eigen::Vector3d v(0.3, -1.2, 2.5), w(-0.7, 0.4, 1.1);
  EXPECT_LT((Skew(v) * w - v.cross(w)).norm(), 1e-15);
  EXPECT_LT((Skew(v) + Skew(v).transpose()).norm(), 1e-15);  // antisymmetric
  EXPECT_LT((Skew(v) * v).norm(), 1e-15);
}

TEST(Geometry, WrapAngleMapsIntoHalfOpenMinusPiToPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(-M_PI), M_PI);  // one value per heading: -pi is +pi
  EXPECT_DOUBLE_EQ(WrapAngle(3 * M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(-3 * M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_NEAR(WrapAngle(2 * M_PI + 0.25), 0.25, 1e-15);
  EXPECT_NEAR(WrapAngle(-2 * M_PI - 0.25), -0.25, 1e-15);
  EXPECT_NEAR(WrapAngle(M_PI + 0.1), -M_PI + 0.1, 1e-15);  // just past +pi comes round to the negative side
  EXPECT_NEAR(WrapAngle(-M_PI + 1e-9), -M_PI + 1e-9, 1e-15);
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -M_PI) << a;
    EXPECT_LE(w, M_PI) << a;
    EXPECT_NEAR(std::remainder(w - a, 2 * M_PI), 0.0, 1e-12) << a;  // the same heading
  }
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Geometry, GravityIsMujocosDefault) {
  mjOption option;
  mj_defaultOption(&option);
  EXPECT_EQ(option.gravity[0], 0.0);
  EXPECT_EQ(option.gravity[1], 0.0);
  EXPECT_EQ(option.gravity[2], -kGravity);
}

}  // namespace
}  // namespace csb
