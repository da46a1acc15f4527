#include "csb/estimator/lcm_adapters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace csb::estimator {
namespace {

ground_truth_t MakeTruth() {
  ground_truth_t t{};
  t.utime = 1000;
  t.sample_seq = 2;
  t.pelvis_orientation[0] = 1.0;
  t.board_planar[0] = 1.0;
  t.board_planar[2] = 0.5;
  t.board_planar_rate[0] = 0.3;
  t.board_planar_rate[1] = 0.4;
  t.nq = 3;
  t.qpos.assign(3, 0.0);
  t.nv = 2;
  t.qvel.assign(2, 0.0);
  return t;
}

TEST(LcmAdapters, TruthBecomesStates) {
  robot_state_t r{};
  board_state_t b{};
  ASSERT_TRUE(TruthToStates(MakeTruth(), &r, &b));
  EXPECT_EQ(r.sample_seq, 2);
  EXPECT_EQ(b.utime, 1000);
  EXPECT_NEAR(b.x, 1.0, 1e-12);
  EXPECT_NEAR(b.theta, 0.5, 1e-12);
  // Signed, along the heading 0.5 rad: 0.3 cos 0.5 + 0.4 sin 0.5.
  EXPECT_NEAR(b.speed, 0.3 * std::cos(0.5) + 0.4 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(r.pelvis_orientation[0], 1.0, 1e-12);
}

TEST(LcmAdapters, BoardRollingBackwardsHasNegativeSpeed) {
  ground_truth_t t = MakeTruth();
  t.board_planar[2] = M_PI / 2;  // heading along +y, rolling towards -y
  t.board_planar_rate[0] = 0.0;
  t.board_planar_rate[1] = -0.4;
  robot_state_t r{};
  board_state_t b{};
  ASSERT_TRUE(TruthToStates(t, &r, &b));
  EXPECT_NEAR(b.speed, -0.4, 1e-12);
}

TEST(LcmAdapters, TruthWithWrongArraySizesIsRefused) {
  robot_state_t r{};
  board_state_t b{};
  ground_truth_t t = MakeTruth();
  t.nq = 35;  // says 35, carries 3
  EXPECT_FALSE(TruthToStates(t, &r, &b));
  t = MakeTruth();
  t.nv = -1;
  EXPECT_FALSE(TruthToStates(t, &r, &b));
  EXPECT_EQ(b.utime, 0);  // outputs untouched
}

TEST(LcmAdapters, TruthWithNanIsRefused) {
  robot_state_t r{};
  board_state_t b{};
  ground_truth_t t = MakeTruth();
  t.board_planar[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(TruthToStates(t, &r, &b));
}

TEST(LcmAdapters, RobotOutputFieldsLandInTheirPlaces) {
  robot_output_t m{};
  m.utime = 77;
  m.motor_position[kRightKneeMotor] = -1.2;
  m.joint_velocity[kLeftTarsusEncoder] = 0.4;
  m.imu_orientation[0] = 0.9;
  m.imu_orientation[3] = 0.1;
  m.imu_angular_velocity[2] = 0.3;
  m.imu_linear_acceleration[2] = 9.8;
  m.imu_data_good = true;
  RobotSample s;
  FromMessage(m, &s);
  EXPECT_EQ(s.utime, 77);
  EXPECT_NEAR(s.motor_position[kRightKneeMotor], -1.2, 1e-12);
  EXPECT_NEAR(s.encoder_velocity[kLeftTarsusEncoder], 0.4, 1e-12);
  EXPECT_NEAR(s.imu_orientation_wxyz[3], 0.1, 1e-12);
  EXPECT_NEAR(s.gyro.z(), 0.3, 1e-12);
  EXPECT_NEAR(s.accel.z(), 9.8, 1e-12);
}

TEST(LcmAdapters, StatesBecomeMessages) {
  RobotState r;
  r.pelvis_orientation = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
  r.joint_position[kLeftToe] = -1.5;
  r.foot_contact[kRightHeelPoint] = true;
  robot_state_t rm{};
  ToMessage(r, &rm);
  EXPECT_NEAR(rm.pelvis_orientation[0], 0.5, 1e-12);
  EXPECT_NEAR(rm.joint_position[kLeftToe], -1.5, 1e-12);
  EXPECT_TRUE(rm.foot_contact[kRightHeelPoint]);
  BoardState b;
  b.psi = 0.2;
  b.position_std = 0.3;
  board_state_t bm{};
  ToMessage(b, &bm);
  EXPECT_NEAR(bm.psi, 0.2, 1e-12);
  EXPECT_NEAR(bm.position_std, 0.3, 1e-12);
}

}  // namespace
}  // namespace csb::estimator
