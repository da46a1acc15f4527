# Safety supervisor of hw_bridge: the last software stage before the motors. Every field is required but one:
# every commanded torque is clamped to the drives' joint-side limits (csb/cassie_joints.h: 112.5, 112.5, 195.2,
# 195.2, 45 N m), the limits the controller plans with. An optional
#   torque_limit: {hip_roll: ..., hip_yaw: ..., hip_pitch: ..., knee: ..., toe: ...}
# narrows that clamp (a first test on the gantry, say); a value above a drive's limit is refused.

# Fallback damping (command timeout, bad command, velocity trip): tau = -damping * joint velocity, N m s/rad.
damping: {hip_roll: 8, hip_yaw: 8, hip_pitch: 8, knee: 8, toe: 2}

# Joint speed above which a sample counts towards a trip, rad/s (about the drives' no-load joint speeds).
velocity_limit: {hip_roll: 12, hip_yaw: 12, hip_pitch: 9, knee: 9, toe: 12}
velocity_trip_samples: 5      # consecutive robot samples (2.5 ms at 2 kHz); the trip latches until restart

command_timeout_ms: 10        # no controller command for this long -> damping
max_command_torque: 500       # |torque| above this (or NaN) marks the whole command invalid -> damping
