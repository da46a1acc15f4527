// Conversions between the LCM messages and the controller's own types: the robot state, the board state and the
// operator's command in; the motor command and the tick's debug out. The node and the tests convert here and
// nowhere else. Allocation-free.
#pragma once

#include <array>
#include <cstdint>

#include <csb/board_state_t.hpp>
#include <csb/cassie_joints.h>
#include <csb/controller_debug_t.hpp>
#include <csb/motor_command_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/qp/qp_status.h>
#include <csb/robot_state_t.hpp>

#include "csb/controller/balance_controller.h"
#include "csb/controller/balance_state.h"
#include "csb/controller/ride_inputs.h"
#include "csb/controller/ride_planner.h"

namespace csb::controller {

// Cassie's pose and velocity in the reduced model's coordinates (q, v); psi and psi_rate, the board's, are left alone.
void FromMessage(const robot_state_t& msg, BalanceState* out);
void FromMessage(const board_state_t& msg, BoardState* out);
void FromMessage(const operator_command_t& msg, RideCommand* out);
// The command's path, pointing into the message: valid while the message lives.
PathPoints PathOf(const operator_command_t& msg);

// The mode, torques and damping of a motor command (the node stamps which sample it answers and its sequence).
void ToTorqueCommand(const std::array<double, kNumMotors>& torque, double damping_gain, motor_command_t* out);
void ToDampingCommand(double damping_gain, motor_command_t* out);

// The debug message's qp_status: 0 solved, 1 iteration bound (the solver's fallback used), 2 not solved
// (infeasible, invalid input or not convex: the previous torques were resent).
int8_t DebugQpStatus(qp::QpStatus status);
// The balance law's and the ride planner's part of the debug message (the node stamps time, mode and tick time).
void ToDebugMessage(const BalanceOutput& balance, const RideDebug& ride, controller_debug_t* out);

}  // namespace csb::controller
