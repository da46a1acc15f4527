# The operator process: the robot's radio (robot_output_t.radio_channel, values in [-1, 1]) -> operator_command_t.
# The channel map and what each control does: docs/operator.md. Every field is required.

rate_hz: 50                   # operator_command_t per second (the controller drops a command older than 0.5 s)
robot_output_timeout_s: 0.1   # no robot_output_t for this long (hw_bridge or the robot gone): stop and stand

channels:                     # radio channel numbers (0..15; 8 is the safe-torque-off switch, hw_bridge's)
  mode: 6                     # three-position switch SB: up damping, middle stand, down ride
  speed: 0                    # left stick, vertical: push to ride faster, pull back to brake
  heading_rate: 3             # right stick, horizontal: turn (right turns right)
  lean: 7                     # two-position switch SC: lean into turns off / on
  speed_limit: 4              # knob S1: the speed limit at full stick

deadband: 0.05                # stick fraction around the centre read as zero
switch_threshold: 0.5         # a switch is at an end position beyond +-0.5

speed:
  limit_min: 0.2              # m/s at full stick with the knob fully down
  limit_max: 1.0              # m/s ... fully up
  acceleration: 0.25          # m/s^2: the desired speed ramps up (and coasts down) at this rate
  braking: 1.0                # m/s^2: ... and falls at this rate with the stick pulled back

heading_rate_max: 0.4         # rad/s at full right stick
hold_course: true             # turn stick centred: hold a straight course (a path through the board along the
                              # heading); false: the heading alone, and the drive gait's sway creeps the board aside
