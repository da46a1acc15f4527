#include "csb/hw_bridge/safety_supervisor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace csb::hw_bridge {
namespace {

using Torque = std::array<double, kNumMotors>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

csb::robot_output_t Sample(double velocity, double stop_switch = 1.0) {
  csb::robot_output_t out{};
  for (int m = 0; m < kNumMotors; ++m) out.motor_velocity[m] = velocity * (m % 2 ? -1 : 1);
  out.radio_channel[8] = stop_switch;
  return out;
}

csb::motor_command_t Command(int64_t utime, double torque, int8_t mode = csb::motor_command_t::MODE_TORQUE) {
  csb::motor_command_t c{};
  c.utime = utime;
  c.mode = mode;
  for (int m = 0; m < kNumMotors; ++m) {
    c.torque[m] = torque;
    c.damping[m] = 3.0;
  }
  return c;
}

class SafetySupervisorTest : public ::testing::Test {
 protected:
  SupervisorMode Step(int64_t t) { return supervisor_.Step(t, &torque_); }
  void ExpectSupervisorDamping(double velocity) {
    const auto kd = config_.damping.PerMotor();
    const auto limit = config_.torque_limit.PerMotor();
    for (int m = 0; m < kNumMotors; ++m) {
      const double expected = std::clamp(-kd[m] * velocity * (m % 2 ? -1 : 1), -limit[m], limit[m]);
      EXPECT_NEAR(torque_[m], expected, 1e-12) << "motor " << m;
    }
  }
  SupervisorConfig config_;  // the documented defaults
  SafetySupervisor supervisor_{config_};
  Torque torque_{};
};

TEST_F(SafetySupervisorTest, BeforeAnyRobotSampleTorquesAreOff) {
  supervisor_.OnCommand(Command(0, 10), 0);
  EXPECT_EQ(Step(0), SupervisorMode::kSafeTorqueOff);
  for (double t : torque_) EXPECT_EQ(t, 0.0);
}

TEST_F(SafetySupervisorTest, WithoutACommandItDamps) {
  supervisor_.OnRobotOutput(Sample(0.5));
  EXPECT_EQ(Step(0), SupervisorMode::kNoCommand);
  ExpectSupervisorDamping(0.5);
}

TEST_F(SafetySupervisorTest, CommandsAreClampedToTheDrivesLimits) {
  supervisor_.OnRobotOutput(Sample(0));
  supervisor_.OnCommand(Command(100, 450), 100);
  EXPECT_EQ(Step(100), SupervisorMode::kCommand);
  const Torque expected = {112.5, 112.5, 195.2, 195.2, 45, 112.5, 112.5, 195.2, 195.2, 45};  // csb/cassie_joints.h
  for (int m = 0; m < kNumMotors; ++m) EXPECT_NEAR(torque_[m], expected[m], 1e-12) << kMotorNames[m];
  EXPECT_EQ(supervisor_.counters().clamped_torques, 10u);
  supervisor_.OnCommand(Command(200, -35), 200);
  Step(200);
  for (double t : torque_) EXPECT_NEAR(t, -35, 1e-12);  // inside every limit: untouched
  EXPECT_EQ(supervisor_.counters().clamped_torques, 10u);
}

TEST_F(SafetySupervisorTest, TenMillisecondsWithoutCommandFallsBackToDampingAndRecovers) {
  supervisor_.OnRobotOutput(Sample(1.0));
  supervisor_.OnCommand(Command(0, 20), 0);
  EXPECT_EQ(Step(10000), SupervisorMode::kCommand);  // exactly the timeout: still fresh
  EXPECT_EQ(Step(10001), SupervisorMode::kCommandTimeout);
  ExpectSupervisorDamping(1.0);
  supervisor_.OnCommand(Command(10500, 20), 10500);
  EXPECT_EQ(Step(10500), SupervisorMode::kCommand);
  EXPECT_EQ(supervisor_.counters().entered[static_cast<int>(SupervisorMode::kCommandTimeout)], 1u);
  EXPECT_EQ(supervisor_.counters().entered[static_cast<int>(SupervisorMode::kCommand)], 2u);
}

TEST_F(SafetySupervisorTest, NaNOrOutOfRangeCommandsAreNeverSent) {
  supervisor_.OnRobotOutput(Sample(0.2));
  supervisor_.OnCommand(Command(0, 20), 0);
  Step(0);
  csb::motor_command_t nan_torque = Command(1, 20);
  nan_torque.torque[3] = kNaN;
  csb::motor_command_t too_big = Command(2, 20);
  too_big.torque[7] = 600;
  csb::motor_command_t bad_mode = Command(3, 20, 9);
  csb::motor_command_t bad_damping = Command(4, 20);
  bad_damping.damping[0] = -1;
  for (const auto& bad : {nan_torque, too_big, bad_mode, bad_damping}) {
    supervisor_.OnCommand(bad, 10);
    EXPECT_EQ(Step(10), SupervisorMode::kInvalidCommand);
    ExpectSupervisorDamping(0.2);
  }
  EXPECT_EQ(supervisor_.counters().invalid_commands, 4u);
  EXPECT_EQ(supervisor_.counters().entered[static_cast<int>(SupervisorMode::kInvalidCommand)], 1u);
  supervisor_.OnCommand(Command(5, 20), 20);
  EXPECT_EQ(Step(20), SupervisorMode::kCommand);
  EXPECT_NEAR(torque_[0], 20, 1e-12);
}

TEST_F(SafetySupervisorTest, VelocityTripNeedsNConsecutiveSamplesAndLatches) {
  supervisor_.OnCommand(Command(0, 20), 0);
  const double fast = 13.0;  // over every joint's limit (12, 12, 9, 9, 12)
  for (int i = 0; i < config_.velocity_trip_samples - 1; ++i) supervisor_.OnRobotOutput(Sample(fast));
  supervisor_.OnRobotOutput(Sample(1.0));  // one slow sample resets the run
  for (int i = 0; i < config_.velocity_trip_samples - 1; ++i) supervisor_.OnRobotOutput(Sample(fast));
  EXPECT_EQ(Step(1), SupervisorMode::kCommand);
  supervisor_.OnRobotOutput(Sample(fast));
  EXPECT_EQ(Step(2), SupervisorMode::kVelocityTrip);
  ExpectSupervisorDamping(fast);  // 8 N m s/rad x 13 rad/s, inside the hip roll drive's 112.5 N m
  EXPECT_NEAR(torque_[kLeftHipRollMotor], -104, 1e-12);
  supervisor_.OnRobotOutput(Sample(0.0));
  supervisor_.OnCommand(Command(3, 20), 3);
  EXPECT_EQ(Step(3), SupervisorMode::kVelocityTrip);  // latched
}

TEST_F(SafetySupervisorTest, OneKneeOverItsOwnLimitTrips) {
  csb::robot_output_t out = Sample(0.0);
  out.motor_velocity[kRightKneeMotor] = 9.5;  // over the knee's 9, under the hip's 12
  for (int i = 0; i < config_.velocity_trip_samples; ++i) supervisor_.OnRobotOutput(out);
  EXPECT_EQ(Step(0), SupervisorMode::kVelocityTrip);
}

TEST_F(SafetySupervisorTest, SafeTorqueOffZeroesEverythingAndOutranksATrip) {
  supervisor_.OnCommand(Command(0, 20), 0);
  supervisor_.OnRobotOutput(Sample(1.0, 0.5));
  EXPECT_EQ(Step(0), SupervisorMode::kSafeTorqueOff);
  for (double t : torque_) EXPECT_EQ(t, 0.0);
  supervisor_.OnRobotOutput(Sample(1.0, kNaN));  // an unreadable switch is off
  EXPECT_EQ(Step(1), SupervisorMode::kSafeTorqueOff);
  supervisor_.OnRobotOutput(Sample(1.0, 1.0));
  EXPECT_EQ(Step(2), SupervisorMode::kCommand);
  for (int i = 0; i < config_.velocity_trip_samples; ++i) supervisor_.OnRobotOutput(Sample(50.0, 0.0));
  EXPECT_EQ(Step(3), SupervisorMode::kSafeTorqueOff);
}

TEST_F(SafetySupervisorTest, DampingAndZeroModesOfTheController) {
  supervisor_.OnRobotOutput(Sample(2.0));
  supervisor_.OnCommand(Command(0, 20, csb::motor_command_t::MODE_DAMPING), 0);
  Step(0);
  for (int m = 0; m < kNumMotors; ++m) EXPECT_NEAR(torque_[m], -3.0 * 2.0 * (m % 2 ? -1 : 1), 1e-12);
  supervisor_.OnCommand(Command(1, 20, csb::motor_command_t::MODE_ZERO), 1);
  Step(1);
  for (double t : torque_) EXPECT_EQ(t, 0.0);
}

TEST_F(SafetySupervisorTest, OlderCommandsAreDropped) {
  supervisor_.OnRobotOutput(Sample(0));
  supervisor_.OnCommand(Command(500, 10), 500);
  supervisor_.OnCommand(Command(400, 30), 600);
  Step(600);
  EXPECT_NEAR(torque_[0], 10, 1e-12);
  EXPECT_EQ(supervisor_.counters().reordered_commands, 1u);
}

TEST_F(SafetySupervisorTest, NonFiniteVelocityUnderDampingSendsZero) {
  csb::robot_output_t out = Sample(0.3);
  out.motor_velocity[2] = kNaN;
  supervisor_.OnRobotOutput(out);
  Step(0);
  EXPECT_EQ(torque_[2], 0.0);
  EXPECT_NEAR(torque_[0], -config_.damping.hip_roll * 0.3, 1e-12);
  EXPECT_EQ(supervisor_.counters().non_finite_outputs, 1u);
}

TEST_F(SafetySupervisorTest, EveryTransitionIsCounted) {
  supervisor_.OnRobotOutput(Sample(0));  // safe_torque_off (initial) -> no_command
  Step(0);
  supervisor_.OnCommand(Command(0, 1), 0);
  Step(0);                                 // -> command
  Step(20000);                             // -> command_timeout
  supervisor_.OnRobotOutput(Sample(0, 0));
  Step(20001);                             // -> safe_torque_off
  EXPECT_EQ(supervisor_.counters().transitions, 4u);
  EXPECT_EQ(supervisor_.mode(), SupervisorMode::kSafeTorqueOff);
}

}  // namespace
}  // namespace csb::hw_bridge
