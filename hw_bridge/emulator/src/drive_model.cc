#include "csb/robot_emulator/drive_model.h"

#include <algorithm>
#include <cmath>

namespace csb::robot_emulator {
namespace {

constexpr double kRpmToRadPerSecond = 2.0 * M_PI / 60.0;

}  // namespace

DriveLimits CassieDriveLimits() {
  constexpr std::array<double, kMotorsPerLeg> rpm = {2900, 2900, 1300, 1300, 5500};
  DriveLimits drives;
  for (int m = 0; m < kNumMotors; ++m) {
    drives.torque_limit[m] = kMotorTorqueLimit[m];
    drives.no_load_speed[m] = rpm[m % kMotorsPerLeg] * kRpmToRadPerSecond / kMotorGearRatio[m];
  }
  return drives;
}

double DeratedTorqueLimit(double torque_limit, double no_load_speed, double velocity) {
  if (!std::isfinite(velocity)) return 0.0;
  const double derated = 2.0 * torque_limit * (1.0 - std::fabs(velocity) / no_load_speed);
  return std::clamp(derated, 0.0, torque_limit);
}

int ClampToDrives(const DriveLimits& drives, const std::array<double, kNumMotors>& velocity,
                  std::array<double, kNumMotors>* torque, std::array<double, kNumMotors>* limit) {
  int clamped = 0;
  for (int m = 0; m < kNumMotors; ++m) {
    const double lim = DeratedTorqueLimit(drives.torque_limit[m], drives.no_load_speed[m], velocity[m]);
    (*limit)[m] = lim;
    double& t = (*torque)[m];
    if (!std::isfinite(t)) {
      t = 0.0;
      ++clamped;
    } else if (std::fabs(t) > lim) {
      t = std::copysign(lim, t);
      ++clamped;
    }
  }
  return clamped;
}

}  // namespace csb::robot_emulator
