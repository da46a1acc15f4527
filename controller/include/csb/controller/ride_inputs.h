// What the riding loops read every tick, in the controller's own terms: the board's planar state and the operator's
// command as the operator gate took it. Filled from the LCM messages by csb/controller/lcm_adapters.h, so that the
// ride planner and the balance law know nothing of the transport.
#pragma once

namespace csb::controller {

// The board's planar state (the simplified model's coordinates, world frame): what the controller uses of the
// estimate. Zero when no board state came for a sample.
struct BoardState {
  double x = 0, y = 0;      // board centre, m
  double theta = 0;         // heading of the board's x axis, rad
  double psi = 0;           // pelvis yaw relative to the board (the rotor), rad
  double phi_b = 0, phi_f = 0;  // back and front pad angles relative to the board, rad
  double xd = 0, yd = 0, thetad = 0, psid = 0;
  double speed = 0;         // along the heading, m/s, forward +
};

// What the operator asks of the riding loops.
struct RideCommand {
  bool ride = false;          // ride; otherwise stand (braking a rolling board to rest first)
  bool speed_loop = false;    // eq. 19; off: no drive gait, the board coasts
  bool lateral_loop = false;  // eq. 17
  bool heading_loop = false;  // eq. 20
  bool lean = false;          // eqs. 21-24
  double desired_speed = 0;         // m/s
  double desired_heading = 0;       // rad, world
  double desired_heading_rate = 0;  // rad/s
  double desired_lateral = 0;       // m, world x (the paper's lateral coordinate)
};

// The operator's path: `count` points (world x, y, m), the last joined to the first when closed; fewer than two
// points is no path. It points into the caller's storage and is valid only during the call it is passed to.
struct PathPoints {
  const double* x = nullptr;
  const double* y = nullptr;
  int count = 0;
  bool closed = false;
};

}  // namespace csb::controller
