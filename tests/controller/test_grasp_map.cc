#include "csb/qp/grasp_map.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace csb::qp {
namespace {

TEST(GraspMap, GivesTotalForceAndMomentAboutTheCom) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Eigen::Vector3d, kNumContactPoints> points;
    Eigen::Matrix<double, 3 * kNumContactPoints, 1> f;
    for (int i = 0; i < kNumContactPoints; ++i) {
      points[i] = Eigen::Vector3d(u(rng), u(rng), u(rng));
      f.segment<3>(3 * i) = 100.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    const Eigen::Vector3d com(u(rng), u(rng), 1.0 + u(rng));
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int i = 0; i < kNumContactPoints; ++i) {
      force += f.segment<3>(3 * i);
      moment += (points[i] - com).cross(Eigen::Vector3d(f.segment<3>(3 * i)));
    }
    const Eigen::Matrix<double, 6, 1> wrench = GraspMap(points, com) * f;
    EXPECT_NEAR((wrench.head<3>() - force).norm(), 0.0, 1e-10);
    EXPECT_NEAR((wrench.tail<3>() - moment).norm(), 0.0, 1e-10);
  }
}

}  // namespace
}  // namespace csb::qp
