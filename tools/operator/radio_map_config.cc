#include "radio_map_config.h"

#include <cmath>
#include <set>

#include "csb/yaml_file.h"

namespace csb::operator_radio {
namespace {

class Reader {
 public:
  Reader(const YAML::Node& root, std::string path) : root_(root), path_(std::move(path)) {}

  double Number(const std::string& section, const std::string& key, double min, double max) const {
    const std::string name = section.empty() ? key : section + "." + key;
    const YAML::Node node = section.empty() ? root_[key] : root_[section][key];
    if (!node) Fail(name, "missing");
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(name, "not a number");
    }
    if (!std::isfinite(value) || value < min || value > max)
      Fail(name, "must be in [" + Format(min) + ", " + Format(max) + "]");
    return value;
  }

  int Channel(const std::string& key) const {
    const double value = Number("channels", key, 0, 15);
    if (value != std::floor(value)) Fail("channels." + key, "must be a whole channel number");
    if (value == 8) Fail("channels." + key, "channel 8 is the robot's safe-torque-off switch, hw_bridge's alone");
    return static_cast<int>(value);
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const {
    throw ConfigError(path_ + ": " + key + ": " + reason);
  }

 private:
  static std::string Format(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  YAML::Node root_;
  std::string path_;
};

}  // namespace

RadioMapConfig LoadRadioMapConfig(const std::string& path) {
  const Reader r(LoadYamlFile<ConfigError>(path), path);
  RadioMapConfig c;
  c.rate_hz = r.Number("", "rate_hz", 1, 1000);
  c.robot_output_timeout_s = r.Number("", "robot_output_timeout_s", 0.001, 1.0);
  c.channels.mode = r.Channel("mode");
  c.channels.speed = r.Channel("speed");
  c.channels.heading_rate = r.Channel("heading_rate");
  c.channels.lean = r.Channel("lean");
  c.channels.speed_limit = r.Channel("speed_limit");
  const std::set<int> distinct = {c.channels.mode, c.channels.speed, c.channels.heading_rate, c.channels.lean,
                                  c.channels.speed_limit};
  if (distinct.size() != 5) r.Fail("channels", "two controls on one channel");
  c.deadband = r.Number("", "deadband", 0, 0.5);
  c.switch_threshold = r.Number("", "switch_threshold", 0.1, 0.9);
  c.speed_limit_min = r.Number("speed", "limit_min", 0, 1.5);
  c.speed_limit_max = r.Number("speed", "limit_max", 0, 1.5);  // the controller's riding envelope
  if (c.speed_limit_max < c.speed_limit_min) r.Fail("speed.limit_max", "must be >= speed.limit_min");
  c.acceleration = r.Number("speed", "acceleration", 0.01, 5);
  c.braking = r.Number("speed", "braking", 0.01, 10);
  c.heading_rate_max = r.Number("", "heading_rate_max", 0, 2);
  return c;
}

}  // namespace csb::operator_radio
