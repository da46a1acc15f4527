# Controller configuration: the force-balance law of Ott et al. (paper eqs. 14-16) for Cassie on the snakeboard.
# Every field is required. Units SI; angles in rad.

urdf_path: ../../models/cassie_reduced.urdf   # relative to this file

balance:
  kp_com: [500, 500, 500]       # N/m       CoM position error, world x, y, z
  kd_com: [100, 100, 100]       # N s/m
  kr: [100, 100, 100]           # N m/rad   pelvis orientation error, pelvis frame
  dr: [50, 50, 50]              # N m s/rad
  kp_hip_yaw: 60                # N m/rad   hip-yaw tracking (eq. 16): the pads follow the feet
  kd_hip_yaw: 2                 # N m s/rad
  joint_damping: [1, 1, 1, 1, 0.2]   # N m s/rad per motor of a leg (hip roll, yaw, pitch, knee, foot)

weights:
  wrench: [10, 10, 10, 1, 1, 1]   # CoM force rows, then torque rows
  hip_yaw_torque: 1.0
  quasi_static: 1.0
  force_norm: 1.0e-4
  edge_regularisation: 1.0e-6
  torque_regularisation: 1.0e-5

target:
  com_height: 0.86              # m above the mean of the four contact points
  com_offset: [0.0, 0.0]        # m, board frame

contact:
  friction_coefficient: 0.6     # the margin's share of the pads' true friction, 0.8 (models/snakeboard.xml)
  friction_margin: 0.75         # share of a surface's true friction the QP assumes (the scenario runner's mu)
  normal_force_min: 20          # N per point
  normal_force_max: 400         # N per point

safety:
  stale_state_ms: 5             # no new state for 5 ms: damping
  max_tilt_rad: 0.6             # pelvis tilt from vertical beyond this: damping, latched
  damping_gain: 4               # N m s/rad in damping mode

delay_compensation:             # the state is predicted over this delay before the solve (docs/realtime.md)
  enabled: true
  actuation_delay_ms: 4         # command to joint torque: Cassie's drives' 3 ms (sim_bridge's torque_delay_steps)
                                # and 1 ms, the middle of the 0-2 ms a link or drive may add that nothing measures:
                                # the rate loop is then never more than 1 ms off (docs/campaigns.md: with 3, 2 of
                                # 100 velocity draws fell, with 4 none)
  transport_delay: measured     # measured: the bridge's figure on each state (docs/realtime.md), or configured
  transport_delay_ms: 0.5       # sample to command: the value until one is measured (and with configured, always)
  rate_gain_tuned_delay_ms: 3.5 # sample to torque at which balance.dr was tuned; a longer horizon h: dr x 3.5/h

qp:
  max_iterations: 60

ride:
  frequency: 8.0                # rad/s, w of the drive gait at rest (1.3 Hz): with the rotor at its acceleration
                                # limit the thrust near rest is 0.056 a_p rotor_acceleration_max, w only sets a_r
  frequency_max: 10.0           # rad/s, w from frequency_full_speed up: thrust grows as w^2 at a given swing
  brake_frequency_max: 10.0     # rad/s, w at speed while the gait brakes (its thrust against the asked direction)
  frequency_full_speed: 0.8     # m/s
  amplitude_max: 0.2            # rad, |a|, the speed loop's signed thrust command
  rotor_amplitude_max: 0.2      # rad, pelvis yaw: psi = a_r sin(w t), a_r = min(|a|, this)
  pad_amplitude_max: 0.13       # rad, a_p: the swinging pad turns by 2 a_p about the offset
  brake_pad_amplitude_max: 0.15 # rad, a_p while braking (the back pad swings against the motion): with it one
                                # degree down is held at 0.5 m/s (0.13 ran away to 2.1 m/s); 0.15 driving slid
                                # the feet and fell from 0.6 m/s up (docs/controller.md, "Limits on the lossy board")
  board_yaw_per_rotor: 0.8      # the board's heading rocks by this times the rotor's swing (the rider's yaw inertia
                                # is the larger): at speed v it sways the path sideways at v w 0.8 a_r, held to the
                                # pad's swing budget
  rotor_acceleration_max: 16    # rad/s^2, a_r w^2: the rotor's yaw reaction the feet hold on the pads
                                # (docs/controller.md, "Limits on the lossy board")
  sway_anticipation: 0.5        # share of the gait's periodic sway the CoM rides out on the pendulum path that keeps
                                # the centre of pressure at the feet's centre (0: it follows the feet). Circle heading
                                # RMS 0.036 rad at 0.5, 0.052 at 1.0, 0.101 at 0; 1.0 fell with 10 % of states lost
  sway_fade_horizon_ms: [4.5, 6.0]  # the share fades to 0 between these prediction horizons: at the robot's 3.5 ms
                                # it steadies the turns, with 3 ms more (6.5 ms) it made the rider fall at 1.0 and 0.5
  stop_speed: 0.03              # m/s: asked for rest and this slow, the gait stops
  stand_brake_speed: 0.1        # m/s: standing on a board rolling faster than this (pushed, or after a ride), or
                                # without a fresh operator command: brake to stop_speed first
  offset_max: 0.16              # rad, |c|, steering offset
  offset_rate: 1.0              # rad/s, slew limit on c
  hip_yaw_limit: 0.3            # rad, |a| + |c| (joint range 0.39)
  swing_budget: 0.6             # the swinging pad's 2 a_p turns the board by tan(2 a_p) / 2l; at speed v the feet
                                # carry v^2 tan(2 a_p) / 2l sideways at the gait frequency, unleaned: this share of
                                # g min(foot_half_length / com_height, mu) (0.55 m/s^2 with the values here), less
                                # the turn's own v^2 tan(c) / l (0.33 before the gait's w and rotor limit rose)
  foot_half_length: 0.08        # m, half the toe-heel distance of a foot (models/cassie.xml: 0.16 m)
  amplitude_rate: 0.2           # rad/s, slew limit on a
  kv: 1.5                       # rad per m/s, eq. 19: a = -kv (v - v_d) (3 with the weaker gait: the stronger one
                                # rode a slow speed limit cycle with it, 0.194 for 0.2 m/s)
  ki_speed: 0.5                 # rad per m, integral of the speed error: no steady-state offset
  k_heading: 1.1                # 1/s: heading rate asked per rad of heading error (eq. 20 scheduled with speed)
  d_heading: 0.0                # heading rate asked per rad/s of heading-rate error
  steering_speed_min: 0.2       # m/s: slower than this, the steering inverts the yaw response of this speed
  k_lateral: 0.5                # 1/s: lateral error -> heading correction k e / v (eq. 17 in cascade, scheduled)
  d_lateral: 0.25               # lateral rate -> heading correction d e_rate / v
  lateral_heading_max: 0.4      # rad
  lean_max: 0.25                # rad
  pad_slip_tau: 0.2             # s, the feet's measured yaw slip on the pads, low-passed, is turned out by the hips
  pad_filter_tau: 1.0           # s, pad angles averaged for the turn radius when nearly stopped
  half_axle_distance: 0.135     # m, l of the board (models/snakeboard.xml)
  operator_timeout: 0.5         # s without an operator command: back to standing
  front_pad_leg: left           # the left foot stands on the front pad (models/README.md)

bindings:                       # the feet held to the pads (controller --bindings, with sim_bridge --bindings N):
                                # these replace the friction contact's limits (docs/controller.md, "Bindings")
  friction_coefficient: 1.2     # the QP's mu: the binding takes the shear beyond the pads' friction
  swing_acceleration_max: 0.8   # m/s^2 (ride.swing_budget gives 0.55 with the friction contact)
  rotor_acceleration_max: 24    # rad/s^2 (16 with the friction contact: the feet's torsional grip)
  pad_amplitude_max: 0.17       # rad (0.13; 0.17 walked the feet off the pads without bindings)
  brake_pad_amplitude_max: 0.17 # rad (0.15 with the friction contact)
  frequency: 8.0                # rad/s, w at rest: 12 (with 36 rad/s^2) held 0.3 m/s up one degree (0.006 at 8)
                                # but broke the 600 N bindings on the flat at 2.9 s
  frequency_max: 16.0           # rad/s, w at speed (10): 10, 12, 14, 16 held 0.78, 0.89, 0.94, 1.00 for 1 m/s
  brake_frequency_max: 12.0     # rad/s, w at speed while braking: the stop from 0.8 m/s fell at 2.5 s at 16; the
                                # shove took 9.85 s to be taken out at 10

# Joint-side torque limits used by the controller, motor order (L hip roll, yaw, pitch, knee, foot, R ...).
torque_limit: [112.5, 112.5, 195.2, 195.2, 45.0, 112.5, 112.5, 195.2, 195.2, 45.0]
