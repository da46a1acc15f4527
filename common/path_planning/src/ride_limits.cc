#include "csb/path_planning/ride_limits.h"

#include <cmath>
#include <cstdio>

#include <csb/snakeboard/turning.h>

namespace csb::path_planning {

CurvatureLimit MaxCurvature(const RideLimits& limits, double speed) {
  CurvatureLimit out;
  const snakeboard::TurnGeometry turn =
      snakeboard::Turn(-limits.pad_angle_max, limits.pad_angle_max, limits.half_axle_distance);
  out.curvature = std::fabs(turn.curvature);
  char buf[160];
  std::snprintf(buf, sizeof buf, "pad angles +-%.3g rad (eqs. 21-22, l = %.3g m)", limits.pad_angle_max,
                limits.half_axle_distance);
  out.binding = buf;
  const double v2 = speed * speed;
  if (v2 > 1e-9) {
    const double lateral = limits.lean ? limits.gravity * std::tan(limits.lean_max)
                                       : limits.friction_use * limits.friction_coefficient * limits.gravity;
    if (lateral / v2 < out.curvature) {
      out.curvature = lateral / v2;
      std::snprintf(buf, sizeof buf, limits.lean ? "lean limit %.3g rad at %.3g m/s (eq. 23)"
                                                 : "foot friction %.3g unleaned at %.3g m/s",
                    limits.lean ? limits.lean_max : limits.friction_coefficient, speed);
      out.binding = buf;
    }
  }
  return out;
}

}  // namespace csb::path_planning
