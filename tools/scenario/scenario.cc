#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <csb/path_planning/corner_rounding.h>
#include <csb/path_planning/planner.h>

namespace csb::scenario {

const std::vector<std::string>& ScenarioNames() {
  static const std::vector<std::string> names = {"stand",  "push",   "velocity", "stop",     "incline",
                                                   "circle", "sinusoid", "obstacles", "coast"};
  return names;
}

ScenarioSpec NamedScenario(const std::string& name) {
  ScenarioSpec s;
  s.name = name;
  s.scene = "scene_flat.xml";
  if (name == "stand") {
    s.duration_s = 20.0;
    s.ride = false;
  } else if (name == "push") {
    s.duration_s = 20.0;
    s.ride = false;
    s.push_start_s = 10.0;
    s.push_duration_s = 0.1;
    s.push_force_y = 100.0;  // N for 0.1 s: a 10 N s lateral impulse (along the board axis)
  } else if (name == "velocity") {
    s.duration_s = 30.0;
    s.desired_speed = 0.5;
  } else if (name == "stop") {
    s.duration_s = 30.0;
    s.desired_speed = 0.5;
    s.speed_profile = {{15.0, 0.0}};  // ride at 0.5 m/s, then come to rest and stay there
  } else if (name == "incline") {
    s.duration_s = 30.0;
    s.desired_speed = 0.3;
    s.slope = 0.003;  // uphill along the initial heading, inside what the gait climbs (docs/controller.md)
  } else if (name == "circle") {
    s.duration_s = 40.0;
    s.desired_speed = 0.5;
    s.heading_law = HeadingLaw::kRamp;
  } else if (name == "sinusoid") {
    s.duration_s = 20.0;
    s.initial_speed = 0.8;
    s.desired_speed = 0.8;
    s.heading_law = HeadingLaw::kSine;
    s.drive = false;  // paper V-C: ridden from its initial speed with the turning controller alone
  } else if (name == "obstacles") {
    s.duration_s = 40.0;
    s.initial_speed = 0.2;
    s.desired_speed = 0.3;
    s.obstacles = {{-0.1, 2.5, 0.2}, {0.1, 5.5, 0.2}};  // sim_bridge adds them to the scene
    s.path_kind = PathKind::kPaperLobes;
  } else if (name == "coast") {
    // Coast-down (tools/identify --coast): the rider stands on the rolling board with the drive gait off, as in
    // the sinusoid; the heading and lateral loops keep it straight. Standing mode would brake the board.
    s.duration_s = 15.0;
    s.initial_speed = 1.0;
    s.desired_speed = 1.0;
    s.drive = false;
  } else {
    throw std::invalid_argument("unknown scenario '" + name + "'");
  }
  return s;
}

double DesiredSpeed(const ScenarioSpec& s, double t) {
  double v = s.desired_speed;
  for (const auto& [from, speed] : s.speed_profile)
    if (t >= from) v = speed;
  return v;
}

std::vector<std::pair<double, double>> ParseSpeedProfile(const std::string& text) {
  std::vector<std::pair<double, double>> profile;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const size_t colon = item.find(':');
    size_t used_t = 0, used_v = 0;
    double t = NAN, v = NAN;
    try {
      if (colon == std::string::npos) throw std::invalid_argument("");
      t = std::stod(item.substr(0, colon), &used_t);
      v = std::stod(item.substr(colon + 1), &used_v);
    } catch (const std::exception&) {
      throw std::invalid_argument("speed profile entry '" + item + "' is not TIME:SPEED");
    }
    if (used_t != colon || used_v != item.size() - colon - 1 || !std::isfinite(t) || !std::isfinite(v))
      throw std::invalid_argument("speed profile entry '" + item + "' is not TIME:SPEED");
    if (t < 0 || (!profile.empty() && t <= profile.back().first))
      throw std::invalid_argument("speed profile times must be >= 0 and increasing (at '" + item + "')");
    profile.emplace_back(t, v);
    start = comma + 1;
  }
  return profile;
}

double DesiredHeading(const ScenarioSpec& s, double t, double* rate) {
  *rate = 0.0;
  if (s.heading_law == HeadingLaw::kRamp && t > s.turn_start_s) {
    *rate = s.turn_rate;
    return s.turn_rate * (t - s.turn_start_s) + s.heading_offset;
  }
  if (s.heading_law == HeadingLaw::kSine) {
    *rate = s.sine_amplitude * s.sine_frequency * std::cos(s.sine_frequency * t);
    return s.sine_amplitude * std::sin(s.sine_frequency * t) + s.heading_offset;
  }
  return s.heading_offset;
}

void PreparePath(ScenarioSpec* s) {
  if (s->path_kind != PathKind::kWaypoints && s->path_kind != PathKind::kPlanned) return;
  path_planning::RideLimits limits;
  limits.lean = s->lean;
  limits.friction_coefficient = s->friction_coefficient;
  double speed = std::fabs(s->desired_speed);
  for (const auto& entry : s->speed_profile) speed = std::max(speed, std::fabs(entry.second));
  const path_planning::CurvatureLimit limit = path_planning::MaxCurvature(limits, speed);
  if (s->path_kind == PathKind::kWaypoints) {
    // Corners as wide as the legs allow (up to 10 times the smallest radius): gentler than the limit wherever
    // there is room.
    const double min_radius = 1.0 / limit.curvature;
    const path_planning::RoundedPath r =
        path_planning::RoundCorners(s->waypoints, min_radius, 10 * min_radius, 0.05, s->path_closed);
    if (!r.ok) throw std::invalid_argument("path: " + r.error + " (" + limit.binding + ")");
    s->path = r.points;
    return;
  }
  path_planning::PlanRequest q;
  q.start = {s->initial_x, s->initial_y};
  q.start_heading = s->initial_heading;
  q.goal = s->goal;
  q.speed = speed;
  q.limits = limits;
  for (const Obstacle& o : s->obstacles) q.obstacles.push_back({o.x, o.y, o.radius});
  const path_planning::PlanResult r = path_planning::PlanPath(q);
  if (!r.ok) throw std::invalid_argument("goal: no feasible path: " + r.error);
  s->path = r.points;
}

double DesiredLateral(const ScenarioSpec& s, double y, double* slope, double* second_derivative) {
  *slope = *second_derivative = 0.0;
  // Around each obstacle, one lobe of A sin(y - y_0) with its peak beside the obstacle, away from its side.
  if (s.path_kind != PathKind::kPaperLobes) return 0.0;
  for (const Obstacle& o : s.obstacles) {
    const double y0 = o.y - M_PI / 2;
    if (y < y0 || y > y0 + M_PI) continue;
    const double side = o.x <= 0 ? 1.0 : -1.0;
    *slope = side * s.path_amplitude * std::cos(y - y0);
    *second_derivative = -side * s.path_amplitude * std::sin(y - y0);
    return side * s.path_amplitude * std::sin(y - y0);
  }
  return 0.0;
}

operator_command_t OperatorCommandAt(const ScenarioSpec& s, double t, const board_state_t& board) {
  operator_command_t c{};
  c.utime = static_cast<int64_t>(std::llround(t * 1e6));
  c.num_path_points = 0;
  if (!s.ride) {
    c.mode = operator_command_t::MODE_STAND;
    return c;
  }
  c.mode = operator_command_t::MODE_RIDE;
  c.speed_loop = s.drive;
  c.lean = s.lean;
  if (!s.path.empty()) {
    // The controller follows the path itself: its heading, lateral error and the stop at its end.
    c.desired_speed = DesiredSpeed(s, t);
    c.num_path_points = static_cast<int32_t>(s.path.size());
    c.path_x.resize(s.path.size());
    c.path_y.resize(s.path.size());
    for (size_t i = 0; i < s.path.size(); ++i) c.path_x[i] = s.path[i].x, c.path_y[i] = s.path[i].y;
    c.path_closed = s.path_closed;
    c.desired_heading = s.heading_offset;
    return c;
  }
  c.desired_speed = DesiredSpeed(s, t);
  double heading_rate = 0.0;
  c.desired_heading = DesiredHeading(s, t, &heading_rate);
  c.desired_heading_rate = heading_rate;
  // Under a constant law along world +y the lateral loop holds x = x_d(y) (0, or the paper's lobes); in any other
  // direction, or under a turning law, the heading loop alone steers.
  const bool along_y = std::fabs(s.heading_offset - M_PI / 2) < 1e-3;  // a file's 1.5708 is pi/2
  c.lateral_loop = s.heading_law == HeadingLaw::kConstant && along_y;
  c.heading_loop = !c.lateral_loop;
  double slope = 0.0, curvature = 0.0;
  c.desired_lateral = DesiredLateral(s, board.y, &slope, &curvature);
  // Along +y: the line through the start, or the spec's reference line.
  if (s.path_kind == PathKind::kNone) c.desired_lateral += std::isnan(s.reference_x) ? s.initial_x : s.reference_x;
  c.desired_lateral_rate = slope * board.yd;
  if (c.lateral_loop) {
    // Along the path x_d(y) the heading is its tangent: pi/2 - atan(dx_d/dy), turning as the board moves along y.
    c.desired_heading = s.heading_offset - std::atan(slope);
    c.desired_heading_rate = -curvature * board.yd / (1.0 + slope * slope);
  }
  return c;
}

}  // namespace csb::scenario
