#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace csb::scenario {

const std::vector<std::string>& ScenarioNames() {
  static const std::vector<std::string> names = {"stand",  "push",   "velocity", "stop",
                                                   "incline", "circle", "sinusoid", "obstacles"};
  return names;
}

ScenarioSpec NamedScenario(const std::string& name) {
  ScenarioSpec s;
  s.name = name;
  s.scene = "scene_flat.xml";
  if (name == "stand") {
    s.duration_s = 20.0;
  } else if (name == "push") {
    s.duration_s = 20.0;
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
    s.slope = 0.0175;  // 1 degree, uphill along the initial heading
  } else if (name == "circle") {
    s.duration_s = 40.0;
    s.desired_speed = 0.5;
  } else if (name == "sinusoid") {
    s.duration_s = 20.0;
    s.initial_speed = 0.8;
    s.desired_speed = 0.8;
  } else if (name == "obstacles") {
    s.scene = "scene_obstacles.xml";
    s.duration_s = 40.0;
    s.initial_speed = 0.2;
    s.desired_speed = 0.3;
    s.obstacles = {{-0.1, 2.5, 0.2}, {0.1, 5.5, 0.2}};  // as placed in models/scene_obstacles.xml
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
  if (s.name == "circle" && t > s.turn_start_s) {
    *rate = s.turn_rate;
    return s.turn_rate * (t - s.turn_start_s) + M_PI / 2;
  }
  if (s.name == "sinusoid") {
    *rate = s.sine_amplitude * s.sine_frequency * std::cos(s.sine_frequency * t);
    return s.sine_amplitude * std::sin(s.sine_frequency * t) + M_PI / 2;
  }
  return M_PI / 2;
}

double DesiredLateral(const ScenarioSpec& s, double y, double* slope, double* second_derivative) {
  *slope = *second_derivative = 0.0;
  // Around each obstacle, one lobe of A sin(y - y_0) with its peak beside the obstacle, away from its side.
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
  if (s.name == "stand" || s.name == "push") {
    c.mode = operator_command_t::MODE_STAND;
    return c;
  }
  c.mode = operator_command_t::MODE_RIDE;
  // The sinusoid (paper V-C) is ridden from its initial speed with the turning controller alone: no drive gait.
  c.speed_loop = s.name != "sinusoid";
  c.desired_speed = DesiredSpeed(s, t);
  double heading_rate = 0.0;
  c.desired_heading = DesiredHeading(s, t, &heading_rate);
  c.desired_heading_rate = heading_rate;
  c.heading_loop = s.name == "circle" || s.name == "sinusoid";
  c.lateral_loop = s.name == "velocity" || s.name == "stop" || s.name == "incline" || s.name == "obstacles";
  double slope = 0.0, curvature = 0.0;
  c.desired_lateral = DesiredLateral(s, board.y, &slope, &curvature);
  c.desired_lateral_rate = slope * board.yd;
  if (c.lateral_loop) {
    // Along the path x_d(y) the heading is its tangent: pi/2 - atan(dx_d/dy), turning as the board moves along y.
    c.desired_heading = M_PI / 2 - std::atan(slope);
    c.desired_heading_rate = -curvature * board.yd / (1.0 + slope * slope);
  }
  c.lean = s.lean;
  return c;
}

}  // namespace csb::scenario
