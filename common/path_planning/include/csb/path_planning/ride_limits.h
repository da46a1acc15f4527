// How tightly the board can turn at a speed: the steering geometry of the pads (paper eqs. 21-22 at the pad-angle
// limit) and the lateral acceleration the rider can hold, leaning (eq. 23, lean limit) or not (foot friction).
#pragma once

#include <string>

namespace csb::path_planning {

struct RideLimits {
  double half_axle_distance = 0.135;  // l, m (models/snakeboard.xml)
  // Steering offset the planner may spend on the path's curvature: the controller's offset_max (0.16 rad) less a
  // reserve for its feedback on the cross-track and heading errors.
  double pad_angle_max = 0.10;        // rad
  bool lean = true;
  double lean_max = 0.25;             // rad, the controller's lean limit
  double friction_coefficient = 0.8;  // mu of the feet on the pads
  double friction_use = 0.5;          // share of mu a turn may take unleaned (the gait needs the rest)
  double gravity = 9.81;
};

struct CurvatureLimit {
  double curvature = 0;  // 1/m, the largest |kappa| rideable at the speed
  std::string binding;   // which limit sets it
};

// The smaller of: the pads at +-pad_angle_max (eqs. 21-22: front +c, back -c), and the lateral acceleration
// v^2 kappa <= g tan(lean_max) leaning (eq. 23 inverted) or mu_use g unleaned.
CurvatureLimit MaxCurvature(const RideLimits& limits, double speed);

}  // namespace csb::path_planning
