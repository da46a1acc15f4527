// Cassie's drives as the robot applies them: each torque is clamped to the drive's limit, which falls with speed
// (tau_lim = 2 tau_max (1 - |w| / w_max), clipped to [0, tau_max]): a motor near its no-load speed has no torque left.
#pragma once

#include <array>

#include <csb/cassie_joints.h>

namespace csb::robot_emulator {

struct DriveLimits {
  std::array<double, kNumMotors> torque_limit{};   // joint side at rest, N m: the drive's reported torqueLimit
  std::array<double, kNumMotors> no_load_speed{};  // joint side, rad/s
};

// The robot's drives: at rest the joint-side limits of csb/cassie_joints.h (kMotorTorqueLimit: 4.5, 4.5, 12.2,
// 12.2, 0.9 N m motor side through the gears, as Agility's simulator clamps), the one set the whole stack uses;
// no-load speeds 2900, 2900, 1300, 1300, 5500 rpm motor side, through the gear ratios of csb/cassie_joints.h.
DriveLimits CassieDriveLimits();

// The limit of one drive at joint speed `velocity`; a non-finite speed leaves no torque.
double DeratedTorqueLimit(double torque_limit, double no_load_speed, double velocity);

// Clamps each torque to its drive's derated limit at the given joint speeds, writes the limits used to *limit and
// returns how many torques were clamped. A non-finite torque becomes 0 (and counts as clamped).
int ClampToDrives(const DriveLimits& drives, const std::array<double, kNumMotors>& velocity,
                  std::array<double, kNumMotors>* torque, std::array<double, kNumMotors>* limit);

}  // namespace csb::robot_emulator
