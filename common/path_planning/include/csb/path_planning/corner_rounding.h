// A waypoint polyline made rideable: every corner is replaced by a circular arc tangent to both legs, as wide as
// the legs allow up to a preferred radius, and refused when a corner would need a radius below the board's
// smallest (1 / MaxCurvature). The result is sampled densely for the controller's path follower.
#pragma once

#include <string>
#include <vector>

#include "csb/path_planning/path.h"

namespace csb::path_planning {

struct RoundedPath {
  bool ok = false;
  std::string error;            // why not, naming the corner
  std::vector<Point2> points;   // sampled every `spacing` or closer
  double min_radius = 0;        // of the arcs used, m (infinite when there was no corner)
};

// min_radius: the smallest arc allowed; preferred_radius (>= min_radius): the arc tried first at every corner;
// a corner whose legs (shared with the neighbouring corners) are too short for it gets the widest arc that fits.
RoundedPath RoundCorners(const std::vector<Point2>& waypoints, double min_radius, double preferred_radius,
                         double spacing, bool closed = false);

}  // namespace csb::path_planning
