#include "radio_map_config.h"

#include <cmath>
#include <set>
#include <string>

#include "csb/yaml_file.h"

namespace csb::operator_radio {
namespace {

int Channel(const YamlFile& r, const std::string& key) {
  const double value = r.Number(key, 0, 15);
  if (value != std::floor(value)) r.Fail(key, "must be a whole channel number");
  if (value == 8) r.Fail(key, "channel 8 is the robot's safe-torque-off switch, hw_bridge's alone");
  return static_cast<int>(value);
}

}  // namespace

RadioMapConfig LoadRadioMapConfig(const std::string& path) {
  const YamlFile r = YamlFile::Load(path);
  RadioMapConfig c;
  c.rate_hz = r.Number("rate_hz", 1, 1000);
  c.robot_output_timeout_s = r.Number("robot_output_timeout_s", 0.001, 1.0);
  c.channels.mode = Channel(r, "channels.mode");
  c.channels.speed = Channel(r, "channels.speed");
  c.channels.heading_rate = Channel(r, "channels.heading_rate");
  c.channels.lean = Channel(r, "channels.lean");
  c.channels.speed_limit = Channel(r, "channels.speed_limit");
  const std::set<int> distinct = {c.channels.mode, c.channels.speed, c.channels.heading_rate, c.channels.lean,
                                  c.channels.speed_limit};
  if (distinct.size() != 5) r.Fail("channels", "two controls on one channel");
  c.deadband = r.Number("deadband", 0, 0.5);
  c.switch_threshold = r.Number("switch_threshold", 0.1, 0.9);
  c.speed_limit_min = r.Number("speed.limit_min", 0, 1.5);
  c.speed_limit_max = r.Number("speed.limit_max", 0, 1.5);  // the controller's riding envelope
  if (c.speed_limit_max < c.speed_limit_min) r.Fail("speed.limit_max", "must be >= speed.limit_min");
  c.acceleration = r.Number("speed.acceleration", 0.01, 5);
  c.braking = r.Number("speed.braking", 0.01, 10);
  c.heading_rate_max = r.Number("heading_rate_max", 0, 2);
  c.hold_course = r.Bool("hold_course");
  return c;
}

}  // namespace csb::operator_radio
