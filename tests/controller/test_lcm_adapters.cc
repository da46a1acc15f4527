// The controller's message conversions: every field of the robot state, the board state and the operator command
// lands on its own coordinate of the controller's types, and the QP status reaches the debug message as its
// documented 0/1/2.
#include "csb/controller/lcm_adapters.h"

#include <gtest/gtest.h>

#include "csb/controller/safety_monitor.h"

namespace csb::controller {
namespace {

using cassie_model::JointQ;
using cassie_model::JointV;

TEST(ControllerLcmAdapters, RobotStateFillsEachReducedCoordinate) {
  robot_state_t msg{};
  for (int i = 0; i < 3; ++i) {
    msg.pelvis_position[i] = 1 + i;
    msg.pelvis_velocity[i] = 11 + i;
    msg.pelvis_angular_velocity[i] = 21 + i;
  }
  const double roll30[4] = {std::cos(M_PI / 12), std::sin(M_PI / 12), 0, 0};
  for (int i = 0; i < 4; ++i) msg.pelvis_orientation[i] = roll30[i];
  for (int j = 0; j < kNumLegJoints; ++j) {
    msg.joint_position[j] = 100 + j;
    msg.joint_velocity[j] = 200 + j;
  }
  BalanceState s;
  s.psi = 7.0;
  s.psi_rate = 8.0;
  FromMessage(msg, &s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.q[cassie_model::kPelvisPositionQ + i], 1 + i);
    EXPECT_EQ(s.v[cassie_model::kPelvisLinearVelocityV + i], 11 + i);
    EXPECT_EQ(s.v[cassie_model::kPelvisAngularVelocityV + i], 21 + i);
  }
  for (int j = 0; j < kNumLegJoints; ++j) {
    EXPECT_EQ(s.q[JointQ(static_cast<Joint>(j))], 100 + j) << "joint " << j;
    EXPECT_EQ(s.v[JointV(static_cast<Joint>(j))], 200 + j) << "joint " << j;
  }
  // The quaternion keeps its order (w, x, y, z): the safety monitor reads the same tilt from either.
  EXPECT_NEAR(PelvisTilt(s.q.data() + cassie_model::kPelvisQuaternionQ), M_PI / 6, 1e-12);
  EXPECT_EQ(s.psi, 7.0);  // the board's: left alone
  EXPECT_EQ(s.psi_rate, 8.0);
}

TEST(ControllerLcmAdapters, BoardStateFillsEachField) {
  board_state_t msg{};
  msg.x = 1, msg.y = 2, msg.theta = 3, msg.psi = 4, msg.phi_b = 5, msg.phi_f = 6;
  msg.xd = 7, msg.yd = 8, msg.thetad = 9, msg.psid = 10, msg.speed = 11;
  BoardState b;
  FromMessage(msg, &b);
  const double got[] = {b.x, b.y, b.theta, b.psi, b.phi_b, b.phi_f, b.xd, b.yd, b.thetad, b.psid, b.speed};
  for (int i = 0; i < 11; ++i) EXPECT_EQ(got[i], i + 1) << "field " << i;
}

TEST(ControllerLcmAdapters, OperatorCommandKeepsItsLoopsAndPath) {
  operator_command_t msg{};
  msg.mode = operator_command_t::MODE_RIDE;
  msg.speed_loop = msg.lean = true;
  msg.desired_speed = 0.5, msg.desired_heading = 1.0, msg.desired_heading_rate = 0.2, msg.desired_lateral = -3.0;
  msg.num_path_points = 2;
  msg.path_x = {0.0, 1.0};
  msg.path_y = {0.0, 2.0};
  msg.path_closed = true;
  RideCommand c;
  FromMessage(msg, &c);
  EXPECT_TRUE(c.ride);
  EXPECT_TRUE(c.speed_loop && c.lean);
  EXPECT_FALSE(c.heading_loop || c.lateral_loop);
  EXPECT_EQ(c.desired_speed, 0.5);
  EXPECT_EQ(c.desired_heading, 1.0);
  EXPECT_EQ(c.desired_heading_rate, 0.2);
  EXPECT_EQ(c.desired_lateral, -3.0);
  const PathPoints path = PathOf(msg);
  EXPECT_EQ(path.count, 2);
  EXPECT_TRUE(path.closed);
  EXPECT_EQ(path.x[1], 1.0);
  EXPECT_EQ(path.y[1], 2.0);
  msg.mode = operator_command_t::MODE_STAND;
  FromMessage(msg, &c);
  EXPECT_FALSE(c.ride);
}

TEST(ControllerLcmAdapters, QpStatusReachesTheDebugMessageAsZeroOneOrTwo) {
  EXPECT_EQ(DebugQpStatus(qp::QpStatus::kSolved), 0);
  EXPECT_EQ(DebugQpStatus(qp::QpStatus::kIterationLimit), 1);
  EXPECT_EQ(DebugQpStatus(qp::QpStatus::kInfeasible), 2);
  EXPECT_EQ(DebugQpStatus(qp::QpStatus::kInvalidInput), 2);
  EXPECT_EQ(DebugQpStatus(qp::QpStatus::kNotConvex), 2);
}

TEST(ControllerLcmAdapters, CommandsCarryTheirModeTorquesAndDamping) {
  std::array<double, kNumMotors> torque{};
  for (int k = 0; k < kNumMotors; ++k) torque[k] = k - 4.5;
  motor_command_t c{};
  ToTorqueCommand(torque, 3.0, &c);
  EXPECT_EQ(c.mode, +motor_command_t::MODE_TORQUE);
  for (int k = 0; k < kNumMotors; ++k) {
    EXPECT_EQ(c.torque[k], k - 4.5);
    EXPECT_EQ(c.damping[k], 3.0);
  }
  ToDampingCommand(2.0, &c);
  EXPECT_EQ(c.mode, +motor_command_t::MODE_DAMPING);
  for (int k = 0; k < kNumMotors; ++k) {
    EXPECT_EQ(c.torque[k], 0.0);
    EXPECT_EQ(c.damping[k], 2.0);
  }
}

}  // namespace
}  // namespace csb::controller
