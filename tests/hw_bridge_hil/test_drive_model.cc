#include "csb/robot_emulator/drive_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace csb::robot_emulator {
namespace {

TEST(DriveModel, CassieLimitsAtRestAndNoLoadSpeeds) {
  const DriveLimits d = CassieDriveLimits();
  // The stack's one set of drive limits: 4.5, 12.2, 0.9 N m motor side through the gears 25, 16, 50.
  EXPECT_NEAR(d.torque_limit[kLeftHipRollMotor], 4.5 * 25, 1e-9);
  EXPECT_NEAR(d.torque_limit[kRightKneeMotor], 12.2 * 16, 1e-9);
  EXPECT_NEAR(d.torque_limit[kRightFootMotor], 0.9 * 50, 1e-9);
  EXPECT_NEAR(d.no_load_speed[kLeftHipPitchMotor], 1300 * 2 * M_PI / 60 / 16, 1e-9);  // 8.51 rad/s
  EXPECT_NEAR(d.no_load_speed[kLeftFootMotor], 5500 * 2 * M_PI / 60 / 50, 1e-9);
}

TEST(DriveModel, FullTorqueUpToHalfTheNoLoadSpeedThenLinearToZero) {
  EXPECT_NEAR(DeratedTorqueLimit(100, 10, 0), 100, 1e-12);
  EXPECT_NEAR(DeratedTorqueLimit(100, 10, 5), 100, 1e-12);
  EXPECT_NEAR(DeratedTorqueLimit(100, 10, -7.5), 50, 1e-12);
  EXPECT_NEAR(DeratedTorqueLimit(100, 10, 10), 0, 1e-12);
  EXPECT_NEAR(DeratedTorqueLimit(100, 10, 20), 0, 1e-12);
  EXPECT_EQ(DeratedTorqueLimit(100, 10, NAN), 0);
}

TEST(DriveModel, ClampKeepsSignAndZeroesNonFinite) {
  const DriveLimits d = CassieDriveLimits();
  std::array<double, kNumMotors> velocity{}, torque{}, limit{};
  torque[kLeftKneeMotor] = -300;
  torque[kLeftHipYawMotor] = 50;
  torque[kRightHipRollMotor] = NAN;
  velocity[kRightKneeMotor] = 0.75 * d.no_load_speed[kRightKneeMotor];
  torque[kRightKneeMotor] = 200;
  EXPECT_EQ(ClampToDrives(d, velocity, &torque, &limit), 3);
  EXPECT_NEAR(torque[kLeftKneeMotor], -195.2, 1e-9);
  EXPECT_NEAR(torque[kLeftHipYawMotor], 50, 1e-12);
  EXPECT_EQ(torque[kRightHipRollMotor], 0);
  EXPECT_NEAR(torque[kRightKneeMotor], 97.6, 1e-9);  // 2 x 195.2 x (1 - 0.75)
  EXPECT_NEAR(limit[kRightKneeMotor], 97.6, 1e-9);
}

}  // namespace
}  // namespace csb::robot_emulator
