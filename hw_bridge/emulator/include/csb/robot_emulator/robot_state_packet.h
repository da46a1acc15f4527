// The emulated robot's cassie_out_t: the simulator's (sensor-modelled) readings in the fields robot_output_t
// carries, the drives' current torque limits, the safe-torque-off switch, and plausible constants for the rest
// (battery, gear ratios, calibration), as a healthy robot on its stand would report them.
#pragma once

#include <array>

#include <csb/cassie_joints.h>
#include <csb/robot_output_t.hpp>

#include "csb/hw_bridge/cassie_out.h"
#include "csb/robot_emulator/radio_schedule.h"

namespace csb::robot_emulator {

// The fields that do not change while the robot runs.
hw_bridge::CassieOut MakeRobotStatePacket();

// Copies this cycle's readings into *packet: `sensed` as robot_output_t holds them, each drive's derated torque
// limit, the radio's channels and link flags, with channel[8] at 0 when the switch is engaged.
void FillRobotStatePacket(const csb::robot_output_t& sensed, const std::array<double, kNumMotors>& torque_limit,
                          const RadioState& radio, bool safe_torque_off, hw_bridge::CassieOut* packet);

}  // namespace csb::robot_emulator
