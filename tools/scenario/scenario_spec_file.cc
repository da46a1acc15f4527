#include "scenario_spec_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace csb::scenario {
namespace {

// The board's footprint reaches this far from its centre (models/snakeboard.xml: the deck's half-length).
constexpr double kBoardReach = 0.22;

// A number as a reason quotes it: at most two decimals, no trailing zeros ("0", "1.5", "0.27").
std::string Short(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key, const std::string& why) const {
    std::ostringstream msg;
    msg << source_;
    if (node.IsDefined() && node.Mark().line >= 0) msg << ":" << node.Mark().line + 1;
    msg << ": " << key << ": " << why;
    throw SpecError(msg.str());
  }

  void OnlyKeys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) Fail(map, where, "expected a mapping of keys to values");
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (allowed.count(key)) continue;
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(kv.first, where.empty() ? key : where + "." + key, "unknown key (known: " + list + ")");
    }
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "expected a number");
    const std::string& text = n.Scalar();
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(n, key, "expected a number, got '" + text + "'");
    }
    if (!std::isfinite(v)) Fail(n, key, "not a finite number: '" + text + "'");
    return v;
  }

  double Number(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    const double v = Number(n, key);
    if (v < lo || v > hi) {
      std::ostringstream why;
      why << n.Scalar() << " is outside [" << lo << ", " << hi << "]";
      Fail(n, key, why.str());
    }
    return v;
  }

  bool Bool(const YAML::Node& n, const std::string& key) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) Fail(n, key, "expected true or false");
    return b;
  }

  std::string Text(const YAML::Node& n, const std::string& key, const std::set<std::string>& choices) const {
    if (!n.IsScalar()) Fail(n, key, "expected a word");
    const std::string v = n.Scalar();
    if (!choices.empty() && !choices.count(v)) {
      std::string list;
      for (const std::string& c : choices) list += (list.empty() ? "" : " | ") + c;
      Fail(n, key, "'" + v + "' is not one of " + list);
    }
    return v;
  }

  // [[a, b, ...], ...] with `width` numbers in each row.
  std::vector<std::vector<double>> Rows(const YAML::Node& n, const std::string& key, size_t width,
                                        const char* shape) const {
    if (!n.IsSequence()) Fail(n, key, std::string("expected a list of ") + shape);
    std::vector<std::vector<double>> rows;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string item = key + "[" + std::to_string(i) + "]";
      if (!n[i].IsSequence() || n[i].size() != width) Fail(n[i], item, std::string("expected ") + shape);
      std::vector<double> row;
      for (size_t k = 0; k < width; ++k) row.push_back(Number(n[i][k], item));
      rows.push_back(row);
    }
    return rows;
  }

 private:
  std::string source_;
};

void ReadScene(const Reader& r, const YAML::Node& root, ScenarioSpec* s) {
  const bool incline = root["scene"] && r.Text(root["scene"], "scene", {"flat", "incline"}) == "incline";
  if (root["scene"]) {
    s->scene = "scene_flat.xml";
    s->slope = incline ? NamedScenario("incline").slope : 0.0;
  }
  if (root["slope"]) {
    if (!incline) r.Fail(root["slope"], "slope", "a slope needs scene: incline");
    s->slope = r.Number(root["slope"], "slope", -0.2, 0.2);
  }
}

void ReadSpeed(const Reader& r, const YAML::Node& root, ScenarioSpec* s) {
  const YAML::Node n = root["speed"];
  if (!n) return;
  if (n.IsScalar()) {
    s->desired_speed = r.Number(n, "speed", -1.5, 1.5);
    s->speed_profile.clear();
    return;
  }
  const auto rows = r.Rows(n, "speed", 2, "a speed (m/s) or a profile [[time s, speed m/s], ...]");
  if (rows.empty()) r.Fail(n, "speed", "an empty profile");
  s->speed_profile.clear();
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string key = "speed[" + std::to_string(i) + "]";
    if (rows[i][0] < 0 || (i > 0 && rows[i][0] <= rows[i - 1][0]))
      r.Fail(n[i], key, "the profile's times must be >= 0 and increasing");
    if (std::fabs(rows[i][1]) > 1.5) r.Fail(n[i], key, "a speed beyond 1.5 m/s");
    s->speed_profile.emplace_back(rows[i][0], rows[i][1]);
  }
  s->desired_speed = rows[0][1];
}

void ReadHeading(const Reader& r, const YAML::Node& h, ScenarioSpec* s) {
  r.OnlyKeys(h, "heading", {"law", "amplitude", "frequency", "offset", "start", "rate"});
  if (h["law"]) {
    const std::string law = r.Text(h["law"], "heading.law", {"constant", "ramp", "sine"});
    s->heading_law = law == "ramp" ? HeadingLaw::kRamp : law == "sine" ? HeadingLaw::kSine : HeadingLaw::kConstant;
  }
  if (h["amplitude"]) s->sine_amplitude = r.Number(h["amplitude"], "heading.amplitude", -M_PI, M_PI);
  if (h["frequency"]) s->sine_frequency = r.Number(h["frequency"], "heading.frequency", 0.0, 20.0);
  if (h["offset"]) s->heading_offset = r.Number(h["offset"], "heading.offset", -10 * M_PI, 10 * M_PI);
  if (h["start"]) s->turn_start_s = r.Number(h["start"], "heading.start", 0.0, 1e5);
  if (h["rate"]) s->turn_rate = r.Number(h["rate"], "heading.rate", -2.0, 2.0);
}

void ReadPath(const Reader& r, const YAML::Node& p, ScenarioSpec* s) {
  if (p.IsScalar()) {
    if (r.Text(p, "path", {"paper_lobes"}) == "paper_lobes") s->path_kind = PathKind::kPaperLobes;
    return;
  }
  const auto rows = r.Rows(p, "path", 2, "[x, y] waypoints (m)");
  if (rows.size() < 2) r.Fail(p, "path", "a path needs at least two waypoints");
  s->path_kind = PathKind::kWaypoints;
  s->waypoints.clear();
  for (const auto& row : rows) s->waypoints.push_back({row[0], row[1]});
}

// The start pose: sim_bridge and the estimator are started there. A heading law's offset follows the start heading
// unless the spec sets it.
void ReadInitial(const Reader& r, const YAML::Node& n, ScenarioSpec* s) {
  r.OnlyKeys(n, "initial", {"x", "y", "heading", "speed"});
  if (n["speed"]) s->initial_speed = r.Number(n["speed"], "initial.speed", 0.0, 1.5);
  if (n["x"]) s->initial_x = r.Number(n["x"], "initial.x", -1000.0, 1000.0);
  if (n["y"]) s->initial_y = r.Number(n["y"], "initial.y", -1000.0, 1000.0);
  if (n["heading"]) {
    s->initial_heading = r.Number(n["heading"], "initial.heading", -10 * M_PI, 10 * M_PI);
    s->heading_offset = s->initial_heading;
  }
}

void ReadObstacles(const Reader& r, const YAML::Node& n, ScenarioSpec* s) {
  const auto rows = r.Rows(n, "obstacles", 3, "[x, y, radius] (m)");
  s->obstacles.clear();
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    const Obstacle o{rows[i][0], rows[i][1], rows[i][2]};
    if (!(o.radius > 0) || o.radius > 5) r.Fail(n[i], key, "the radius must be in (0, 5] m");
    const double gap = std::hypot(o.x - s->initial_x, o.y - s->initial_y) - o.radius;
    if (gap < kBoardReach + 0.05)
      r.Fail(n[i], key, "the obstacle overlaps the board's start pose at (" + Short(s->initial_x) + ", " +
                            Short(s->initial_y) + ") (it must stay " + Short(kBoardReach + 0.05) + " m clear of it)");
    s->obstacles.push_back(o);
  }
}

void ReadPushes(const Reader& r, const YAML::Node& n, ScenarioSpec* s) {
  const auto rows = r.Rows(n, "pushes", 5, "[start s, duration s, fx, fy, fz] (N, world)");
  if (rows.size() > 1) r.Fail(n[1], "pushes[1]", "sim_bridge applies one push per run");
  s->push_start_s = -1;
  if (rows.empty()) return;
  const auto& p = rows[0];
  if (p[0] < 0) r.Fail(n[0], "pushes[0]", "the start time must be >= 0");
  if (!(p[1] > 0) || p[1] > 10) r.Fail(n[0], "pushes[0]", "the duration must be in (0, 10] s");
  for (int k = 2; k < 5; ++k)
    if (std::fabs(p[k]) > 2000) r.Fail(n[0], "pushes[0]", "a force component beyond 2000 N");
  s->push_start_s = p[0], s->push_duration_s = p[1];
  s->push_force_x = p[2], s->push_force_y = p[3], s->push_force_z = p[4];
}

// A torque on the pelvis (a yaw push): one row [start s, duration s, tx, ty, tz] (N m, world).
void ReadTorquePushes(const Reader& r, const YAML::Node& n, ScenarioSpec* s) {
  const auto rows = r.Rows(n, "torque_pushes", 5, "[start s, duration s, tx, ty, tz] (N m, world)");
  if (rows.size() > 1) r.Fail(n[1], "torque_pushes[1]", "sim_bridge applies one torque push per run");
  s->torque_push_start_s = -1;
  if (rows.empty()) return;
  const auto& p = rows[0];
  if (p[0] < 0) r.Fail(n[0], "torque_pushes[0]", "the start time must be >= 0");
  if (!(p[1] > 0) || p[1] > 10) r.Fail(n[0], "torque_pushes[0]", "the duration must be in (0, 10] s");
  for (int k = 2; k < 5; ++k)
    if (std::fabs(p[k]) > 1000) r.Fail(n[0], "torque_pushes[0]", "a torque component beyond 1000 N m");
  s->torque_push_start_s = p[0], s->torque_push_duration_s = p[1];
  for (int k = 0; k < 3; ++k) s->torque_push[k] = p[2 + k];
}

// A patch of lower friction: [start s, duration s, mu] of the foot-pad contacts in the simulation (the controller
// keeps assuming the spec's mu).
void ReadLowFriction(const Reader& r, const YAML::Node& n, ScenarioSpec* s) {
  if (!n.IsSequence() || n.size() != 3) r.Fail(n, "low_friction", "expected [start s, duration s, mu]");
  const double start = r.Number(n[0], "low_friction", 0.0, 3600.0);
  const double duration = r.Number(n[1], "low_friction", 0.001, 3600.0);
  const double mu = r.Number(n[2], "low_friction", 0.05, 3.0);
  s->low_friction_start_s = start, s->low_friction_duration_s = duration, s->low_friction_mu = mu;
}

ScenarioSpec FromNode(const YAML::Node& root, const std::string& source) {
  const Reader r(source);
  if (!root.IsDefined() || root.IsNull()) r.Fail(root, "(file)", "empty: a spec is a mapping of keys to values");
  r.OnlyKeys(root, "", {"base", "name", "duration", "scene", "slope", "initial", "speed", "drive", "ride", "heading",
                        "path", "path_closed", "goal", "obstacles", "lean", "mu", "board_mass", "rolling_resistance",
                        "bindings", "pushes", "seed", "noise", "reference_x", "torque_pushes", "low_friction"});
  ScenarioSpec s;
  if (root["base"]) {
    std::set<std::string> names(ScenarioNames().begin(), ScenarioNames().end());
    s = NamedScenario(r.Text(root["base"], "base", names));
  }
  if (root["name"]) {
    s.name = r.Text(root["name"], "name", {});
    if (s.name.empty() || s.name.find_first_of("/ \t") != std::string::npos)
      r.Fail(root["name"], "name", "a report directory prefix: no spaces or slashes");
  }
  if (root["duration"]) s.duration_s = r.Number(root["duration"], "duration", 0.01, 3600);
  ReadScene(r, root, &s);
  if (root["initial"]) ReadInitial(r, root["initial"], &s);
  ReadSpeed(r, root, &s);
  if (root["drive"]) s.drive = r.Bool(root["drive"], "drive");
  if (root["ride"]) s.ride = r.Bool(root["ride"], "ride");
  if (root["heading"]) ReadHeading(r, root["heading"], &s);
  if (root["path"]) ReadPath(r, root["path"], &s);
  if (root["path_closed"]) s.path_closed = r.Bool(root["path_closed"], "path_closed");
  if (root["goal"]) {
    const YAML::Node g = root["goal"];
    if (!g.IsSequence() || g.size() != 2) r.Fail(g, "goal", "expected [x, y] (m)");
    s.goal = {r.Number(g[0], "goal"), r.Number(g[1], "goal")};
    s.path_kind = PathKind::kPlanned;
    if (root["path"]) r.Fail(g, "goal", "give a path or a goal to plan one to, not both");
  }
  if (root["obstacles"]) ReadObstacles(r, root["obstacles"], &s);
  if (root["lean"]) s.lean = r.Bool(root["lean"], "lean");
  if (root["mu"]) s.friction_coefficient = r.Number(root["mu"], "mu", 0.05, 2.0);
  if (root["board_mass"]) s.board_mass = r.Number(root["board_mass"], "board_mass", 0.1, 50.0);
  if (root["rolling_resistance"])
    s.rolling_resistance = r.Number(root["rolling_resistance"], "rolling_resistance", 0.0, 0.1);
  if (root["bindings"]) s.bindings = r.Number(root["bindings"], "bindings", 0.0, 1e4);
  if (root["pushes"]) ReadPushes(r, root["pushes"], &s);
  if (root["torque_pushes"]) ReadTorquePushes(r, root["torque_pushes"], &s);
  if (root["low_friction"]) ReadLowFriction(r, root["low_friction"], &s);
  if (root["reference_x"]) s.reference_x = r.Number(root["reference_x"], "reference_x", -1000.0, 1000.0);
  if (root["seed"]) {
    const double seed = r.Number(root["seed"], "seed", 0, 4294967295.0);
    if (seed != std::floor(seed)) r.Fail(root["seed"], "seed", "expected a whole number");
    s.seed = static_cast<uint64_t>(seed);
  }
  if (root["noise"]) s.noise = r.Bool(root["noise"], "noise");
  if (root["path_closed"] && s.path_kind != PathKind::kWaypoints)
    r.Fail(root["path_closed"], "path_closed", "only a waypoint path can be closed");
  if (root["heading"] && s.path_kind != PathKind::kNone)
    r.Fail(root["heading"], "heading", "a heading law and a path exclude each other: the path sets the heading");
  return s;
}

}  // namespace

ScenarioSpec ParseScenarioSpec(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SpecError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return FromNode(root, source);
}

ScenarioSpec LoadScenarioSpecFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SpecError(path + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenarioSpec(text.str(), path);
}

}  // namespace csb::scenario
