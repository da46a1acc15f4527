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

delay_compensation:
  enabled: false
  actuation_delay_ms: 3
  transport_delay: measured
  transport_delay_ms: 0.5
  rate_gain_tuned_delay_ms: 3.5

qp:
  max_iterations: 60

ride:
  frequency: 6.0                # rad/s, w of the drive gait (about 1 Hz)
  amplitude_max: 0.2            # rad, |a|: psi = a sin(w t), hip yaw = +-(c + a sin(w t))
  offset_max: 0.12              # rad, |c|, steering offset
  offset_rate: 0.5              # rad/s, slew limit on c
  hip_yaw_limit: 0.3            # rad, |a| + |c| (joint range 0.39)
  swing_acceleration_max: 0.3   # m/s^2
  amplitude_rate: 0.2           # rad/s, slew limit on a
  kv: 3.0                       # rad per m/s, eq. 19: a = -kv (v - v_d)
  ki_speed: 1.0                 # rad per m
  k_heading: 0.5                # rad/rad, eq. 20
  d_heading: 0.3                # rad s/rad
  k_lateral: 1.0                # rad/m, lateral error -> heading correction (eq. 17 in cascade)
  d_lateral: 0.5                # rad s/m
  lateral_heading_max: 0.4      # rad
  lean_max: 0.25                # rad
  pad_slip_tau: 0.2             # s
  pad_filter_tau: 1.0           # s, pad angles averaged over the gait cycle for the turn radius
  half_axle_distance: 0.135     # m, l of the board (models/snakeboard.xml)
  operator_timeout: 0.5         # s without an operator command: back to standing
  front_pad_leg: left           # the left foot stands on the front pad (models/README.md)

# Joint-side torque limits used by the controller, motor order (L hip roll, yaw, pitch, knee, foot, R ...).
bindings:
  friction_coefficient: 1.2
  swing_acceleration_max: 0.8
  rotor_acceleration_max: 24
  pad_amplitude_max: 0.17
  frequency: 8.0
  frequency_max: 16.0
  brake_frequency_max: 12.0

torque_limit: [112.5, 112.5, 195.2, 195.2, 45.0, 112.5, 112.5, 195.2, 195.2, 45.0]
