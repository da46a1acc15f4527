// The emulator's cycle against a user-PC socket on loopback (run in a private network namespace), on a fake clock.
#include "csb/robot_emulator/robot_emulator.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cmath>

#include <gtest/gtest.h>

namespace csb::robot_emulator {
namespace {

constexpr uint16_t kRobotPort = 25000, kPcPort = 25001;

class RobotEmulatorCycle : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    auto sim = CassieBoardSim::Load(CSB_SCENE, &error);
    ASSERT_TRUE(sim && sim->ResetToStandingPose(&error)) << error;
    hw_bridge::UdpTransport robot;
    ASSERT_TRUE(robot.Open({"127.0.0.2", kPcPort, "127.0.0.1", kRobotPort}, &error)) << error;
    ASSERT_TRUE(pc_.Open({"127.0.0.1", kRobotPort, "127.0.0.2", kPcPort}, &error)) << error;
    EmulatorOptions options;
    options.noise.enabled = false;
    options.noise.torque_delay_steps = 6;
    options.trace_capacity = 100;
    emulator_ = std::make_unique<RobotEmulator>(std::move(sim), std::move(robot), std::nullopt, options);
  }

  void SendCommand(float knee_torque, uint8_t seq) {
    std::array<uint8_t, hw_bridge::kCommandDatagramSize> d{};
    d[0] = seq;
    hw_bridge::CassieUserIn in;
    in.torque[kLeftKneeMotor] = knee_torque;
    hw_bridge::PackCassieUserIn(in, d.data() + hw_bridge::kHeaderSize);
    ASSERT_TRUE(pc_.Send(d.data(), d.size()));
    usleep(2000);  // loopback delivery before the cycle drains the socket
  }

  float AppliedKnee() const {
    return emulator_->trace().row(emulator_->trace().size() - 1).applied_torque[kLeftKneeMotor];
  }

  hw_bridge::UdpTransport pc_;
  std::unique_ptr<RobotEmulator> emulator_;
};

TEST_F(RobotEmulatorCycle, SendsEveryCycleAndAppliesACommandSixCyclesLater) {
  SendCommand(20.0f, 7);
  int64_t t = 1000000;
  emulator_->Cycle(t, false, false);
  std::array<uint8_t, hw_bridge::kRobotDatagramSize> reply{};
  ASSERT_TRUE(pc_.DrainNewest(reply.data(), reply.size()));
  EXPECT_EQ(reply[0], 1);  // the robot's first packet
  EXPECT_EQ(reply[1], 7);  // our sequence number looped back
  EXPECT_EQ(emulator_->counters().replies, 1u);
  for (int k = 1; k <= 6; ++k) {
    EXPECT_NEAR(AppliedKnee(), 0.0, 1e-6) << "cycle " << k;
    emulator_->Cycle(t += 500, false, false);
  }
  EXPECT_NEAR(AppliedKnee(), 20.0, 1e-4);
  EXPECT_EQ(emulator_->counters().replies, 7u) << "a state packet every cycle, command or not";
  EXPECT_EQ(emulator_->counters().cycles_with_command, 1u);
  ASSERT_TRUE(pc_.DrainNewest(reply.data(), reply.size()));
  EXPECT_EQ(reply[0], 1) << "no command since: the robot's number unchanged";
  EXPECT_EQ(reply[1], 7) << "the last command's header repeated";
}

TEST_F(RobotEmulatorCycle, ZeroesTenMillisecondsAfterTheLastPacket) {
  SendCommand(20.0f, 1);
  int64_t t = 1000000;
  emulator_->Cycle(t, false, false);
  while (t < 1000000 + 10000) emulator_->Cycle(t += 500, false, false);
  EXPECT_EQ(emulator_->input_gate().state(), InputState::kCommand);
  EXPECT_NEAR(AppliedKnee(), 20.0, 1e-4);
  emulator_->Cycle(t += 500, false, false);
  EXPECT_EQ(emulator_->input_gate().state(), InputState::kTimeout);
  for (int k = 0; k < 6; ++k) emulator_->Cycle(t += 500, false, false);
  EXPECT_NEAR(AppliedKnee(), 0.0, 1e-6);
}

TEST_F(RobotEmulatorCycle, SafeTorqueOffCutsTheTorqueAtOnce) {
  SendCommand(20.0f, 1);
  int64_t t = 1000000;
  for (int k = 0; k < 8; ++k) emulator_->Cycle(t += 500, false, false);
  EXPECT_NEAR(AppliedKnee(), 20.0, 1e-4);
  SendCommand(20.0f, 2);
  emulator_->Cycle(t += 500, true, false);
  EXPECT_NEAR(AppliedKnee(), 0.0, 1e-6);
  std::array<uint8_t, hw_bridge::kRobotDatagramSize> reply{};
  ASSERT_TRUE(pc_.DrainNewest(reply.data(), reply.size()));
  hw_bridge::CassieOut out;
  hw_bridge::UnpackCassieOut(reply.data() + hw_bridge::kHeaderSize, &out);
  EXPECT_LT(out.radio.channel[8], 1.0f);
}


// The state packet carries the sensors read at the tick, before the cycle's physics is stepped: the reply of a cycle
// must hold the velocities the previous cycle ended with, not the ones of the cycle ahead (the robot is falling with
// zero torque, so the two differ).
TEST_F(RobotEmulatorCycle, AnswersWithTheReadingOfTheTickItselfNotOfTheCycleAhead) {
  int64_t t = 1000000;
  std::array<uint8_t, hw_bridge::kRobotDatagramSize> reply{};
  for (int k = 0; k < 20; ++k) {
    SendCommand(0.0f, static_cast<uint8_t>(k));
    emulator_->Cycle(t += 500, false, false);
    ASSERT_TRUE(pc_.DrainNewest(reply.data(), reply.size())) << "cycle " << k;
  }
  hw_bridge::CassieOut out;
  hw_bridge::UnpackCassieOut(reply.data() + hw_bridge::kHeaderSize, &out);
  const size_t last = emulator_->trace().size() - 1;
  const float sent = out.left_leg.drives[3].velocity;  // left knee
  const float at_tick = emulator_->trace().row(last - 1).motor_velocity[kLeftKneeMotor];
  const float after_step = emulator_->trace().row(last).motor_velocity[kLeftKneeMotor];
  ASSERT_GT(std::fabs(after_step - at_tick), 1e-4) << "the knee is not moving: nothing to tell the two apart";
  EXPECT_NEAR(sent, at_tick, 1e-6);
}

// A model variation's gyro bias (robot_emulator --variation) reaches the user PC in the state packet: the same
// standing robot read with and without it differs by the bias.
float GyroZSent(const SensorBias& bias) {
  std::string error;
  auto sim = CassieBoardSim::Load(CSB_SCENE, &error);
  EXPECT_TRUE(sim && sim->ResetToStandingPose(&error)) << error;
  hw_bridge::UdpTransport robot, pc;
  EXPECT_TRUE(robot.Open({"127.0.0.2", kPcPort, "127.0.0.1", kRobotPort}, &error)) << error;
  EXPECT_TRUE(pc.Open({"127.0.0.1", kRobotPort, "127.0.0.2", kPcPort}, &error)) << error;
  EmulatorOptions options;
  options.noise.enabled = false;
  options.sensor_bias = bias;
  RobotEmulator emulator(std::move(sim), std::move(robot), std::nullopt, options);
  emulator.Cycle(1000000, false, false);
  std::array<uint8_t, hw_bridge::kRobotDatagramSize> reply{};
  EXPECT_TRUE(pc.DrainNewest(reply.data(), reply.size()));
  hw_bridge::CassieOut out;
  hw_bridge::UnpackCassieOut(reply.data() + hw_bridge::kHeaderSize, &out);
  return out.vector_nav.angular_velocity[2];
}

TEST(RobotEmulatorVariation, GyroBiasIsInTheStatePacket) {
  SensorBias bias;
  bias.gyro[2] = 0.0087;
  EXPECT_NEAR(GyroZSent(bias) - GyroZSent(SensorBias{}), 0.0087, 1e-5);
}

}  // namespace
}  // namespace csb::robot_emulator
