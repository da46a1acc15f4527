// The radio map's settings (tools/operator/config/operator.yaml): which of the robot's 16 radio channels is which
// control, the stick deadband, the speed and turn limits and the publishing rate. Every field is required.
#pragma once

#include <string>

#include "csb/config_error.h"

namespace csb::operator_radio {

struct RadioChannelMap {
  int mode = 6;          // three-position switch: damping / stand / ride
  int speed = 0;         // left stick, vertical: desired speed, pulled back brakes
  int heading_rate = 3;  // right stick, horizontal: heading rate (right turns right)
  int lean = 7;          // two-position switch: lean off / on
  int speed_limit = 4;   // knob: the speed limit, from speed_limit_min to speed_limit_max
};

struct RadioMapConfig {
  double rate_hz = 50;                  // operator_command_t published this often
  double robot_output_timeout_s = 0.1;  // no robot_output_t for this long: stop and stand
  RadioChannelMap channels;
  double deadband = 0.05;         // stick fraction around the centre read as zero
  double switch_threshold = 0.5;  // a switch reads at an end position beyond +-this
  double speed_limit_min = 0.2;   // m/s, knob fully down
  double speed_limit_max = 1.0;   // m/s, knob fully up
  double acceleration = 0.25;     // m/s^2: the desired speed ramps up (and coasts down) at this rate
  double braking = 1.0;           // m/s^2: ... and falls at this rate with the stick pulled back
  double heading_rate_max = 0.4;  // rad/s at full right stick
  bool hold_course = true;        // a centred turn stick holds a straight course (a path), not the heading alone
};

using ConfigError = csb::ConfigError;  // "FILE: KEY: REASON"

// Throws ConfigError naming the file, the key and the reason (missing, wrong type, out of range, two controls on
// one channel, channel 8: the safe-torque-off switch, which stays hw_bridge's).
RadioMapConfig LoadRadioMapConfig(const std::string& path);

}  // namespace csb::operator_radio
