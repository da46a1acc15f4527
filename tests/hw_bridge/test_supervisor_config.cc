#include "csb/hw_bridge/supervisor_config.h"

#include <gtest/gtest.h>

#include <string>

namespace csb::hw_bridge {
namespace {

const char kComplete[] = R"(
torque_limit: {hip_roll: 91, hip_yaw: 61, hip_pitch: 92, knee: 191, toe: 41}
damping: {hip_roll: 1, hip_yaw: 2, hip_pitch: 3, knee: 4, toe: 5}
velocity_limit: {hip_roll: 10, hip_yaw: 11, hip_pitch: 12, knee: 13, toe: 14}
velocity_trip_samples: 3
command_timeout_ms: 12.5
max_command_torque: 400
)";

TEST(SupervisorConfig, TheShippedFileClampsToTheDrivesLimits) {
  std::string error;
  const auto c = LoadSupervisorConfig(CSB_HW_BRIDGE_CONFIG_FILE, &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->torque_limit.PerMotor(), kMotorTorqueLimit);
  EXPECT_EQ(c->torque_limit.knee, 195.2);
  EXPECT_EQ(c->command_timeout_us, 10000);
}

TEST(SupervisorConfig, ATorqueLimitAboveADrivesLimitIsRefused) {
  std::string text = kComplete;
  text.replace(text.find("knee: 191"), 9, "knee: 200");
  std::string error;
  EXPECT_FALSE(ParseSupervisorConfig(text, &error));
  EXPECT_NE(error.find("left_knee_motor"), std::string::npos) << error;
}

TEST(SupervisorConfig, EveryFieldIsRead) {
  std::string error;
  const auto c = ParseSupervisorConfig(kComplete, &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->torque_limit.knee, 191);
  EXPECT_EQ(c->damping.PerMotor()[kRightFootMotor], 5);
  EXPECT_EQ(c->velocity_limit.hip_yaw, 11);
  EXPECT_EQ(c->velocity_trip_samples, 3);
  EXPECT_EQ(c->command_timeout_us, 12500);
  EXPECT_EQ(c->max_command_torque, 400);
}

TEST(SupervisorConfig, AMissingFieldIsNamed) {
  std::string text = kComplete;
  text.replace(text.find("knee: 4, "), 9, "");
  std::string error;
  EXPECT_FALSE(ParseSupervisorConfig(text, &error));
  EXPECT_NE(error.find("damping.knee"), std::string::npos) << error;
}

TEST(SupervisorConfig, NegativeLimitsAndZeroTripSamplesAreRejected) {
  std::string text = kComplete;
  text.replace(text.find("toe: 41"), 7, "toe: -4");
  std::string error;
  EXPECT_FALSE(ParseSupervisorConfig(text, &error));
  EXPECT_NE(error.find("torque_limit.toe"), std::string::npos) << error;
  text = kComplete;
  text.replace(text.find("velocity_trip_samples: 3"), 24, "velocity_trip_samples: 0");
  EXPECT_FALSE(ParseSupervisorConfig(text, &error));
  EXPECT_NE(error.find("velocity_trip_samples"), std::string::npos) << error;
}

TEST(SupervisorConfig, AMissingFileIsAClearError) {
  std::string error;
  EXPECT_FALSE(LoadSupervisorConfig("/nonexistent/hw_bridge.yaml", &error));
  EXPECT_NE(error.find("/nonexistent/hw_bridge.yaml: cannot read the file"), std::string::npos) << error;
}

}  // namespace
}  // namespace csb::hw_bridge
