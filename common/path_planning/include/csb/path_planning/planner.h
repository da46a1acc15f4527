// Plans a rideable path from the board's pose to a goal around circular obstacles: a search over poses whose moves
// are arcs within the curvature the board can ride at the commanded speed (ride_limits.h), each checked against
// the clearance (the board's half-width plus a margin). Says why when no such path exists: no way through with
// the clearance at all, or none with turns the board can ride.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "csb/path_planning/path.h"
#include "csb/path_planning/ride_limits.h"

namespace csb::path_planning {

struct Circle {
  double x = 0, y = 0, radius = 0;  // m, world
};

struct PlanRequest {
  Point2 start;
  double start_heading = M_PI / 2;  // rad: the path leaves the start along it
  Point2 goal;
  std::vector<Circle> obstacles;
  double speed = 0.4;               // m/s, the commanded speed along the path
  RideLimits limits;
  double board_half_width = 0.11;   // m: the pads are 0.22 m wide
  double margin = 0.1;              // m, beyond the half-width
  double grid = 0.05;               // m, cell of the route search that tells why no path exists
  double spacing = 0.05;            // m between the path's points
};

struct PlanResult {
  bool ok = false;
  std::string error;                // why no path exists
  std::vector<Point2> points;       // the path, from the start to within 0.1 m of the goal
  double min_clearance = 0;         // m, of the path's centre line from every obstacle's surface
  double max_curvature = 0;         // 1/m, of the path
  double curvature_limit = 0;       // 1/m, MaxCurvature at the request's speed
  std::string curvature_binding;
};

PlanResult PlanPath(const PlanRequest& request);

// Smallest distance of the polyline's points from the obstacles' surfaces (negative inside one); INFINITY with no
// obstacles.
double MinClearance(const std::vector<Point2>& points, const std::vector<Circle>& obstacles);

}  // namespace csb::path_planning
