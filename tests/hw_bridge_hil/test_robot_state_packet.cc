#include "csb/robot_emulator/robot_state_packet.h"

#include <gtest/gtest.h>

#include "csb/hw_bridge/robot_output_conversion.h"

namespace csb::robot_emulator {
namespace {

TEST(RobotStatePacket, CarriesReadingsLimitsAndTheSwitch) {
  hw_bridge::CassieOut packet = MakeRobotStatePacket();
  csb::robot_output_t sensed{};
  sensed.motor_position[kRightKneeMotor] = -1.2;
  sensed.radio_signal_good = true;
  sensed.is_calibrated = true;
  std::array<double, kNumMotors> limit{};
  limit.fill(100.0);
  RadioState radio = DefaultRadio();
  radio.channel[6] = 1.0f;
  FillRobotStatePacket(sensed, limit, radio, false, &packet);
  std::array<uint8_t, hw_bridge::kCassieOutSize> wire{};
  hw_bridge::PackCassieOut(packet, wire.data());
  hw_bridge::CassieOut decoded;
  hw_bridge::UnpackCassieOut(wire.data(), &decoded);
  csb::robot_output_t out{};
  hw_bridge::ToRobotOutput(decoded, 0, 0, &out);
  EXPECT_NEAR(out.motor_position[kRightKneeMotor], -1.2, 1e-6);
  EXPECT_NEAR(out.motor_torque_limit[kLeftFootMotor], 100.0, 1e-6);
  EXPECT_NEAR(out.radio_channel[8], 1.0, 1e-9);
  EXPECT_TRUE(out.radio_signal_good);
  EXPECT_NEAR(out.radio_channel[6], 1.0, 1e-9) << "the transmitter's channels reach the user PC";
  EXPECT_NEAR(decoded.left_leg.drives[2].gear_ratio, 16.0, 1e-6);

  FillRobotStatePacket(sensed, limit, radio, true, &packet);
  EXPECT_LT(packet.radio.channel[8], 1.0f);  // hw_bridge reads this as safe-torque-off

  radio.signal_good = false;
  FillRobotStatePacket(sensed, limit, radio, false, &packet);
  hw_bridge::ToRobotOutput(packet, 0, 0, &out);
  EXPECT_FALSE(out.radio_signal_good) << "a lost radio link shows in the robot's output";
}

}  // namespace
}  // namespace csb::robot_emulator
