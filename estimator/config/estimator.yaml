# Estimator configuration. Every field is required; units SI and radians. docs/estimator.md explains each choice.

board:                        # geometry of models/snakeboard.xml
  half_length: 0.135          # l, board centre to each pad pivot, m
  wheel_radius: 0.034         # m, rolling radius: the 0.035 m spheres sink 2 mm into the ground and touch it half-way
  wheel_track: 0.16           # distance between the two wheels of an axle, m
  contact_point_height: 0.11  # foot contact-point centres above the ground when on the pads: pad top 0.09 + 0.02, m

board_filter:
  wheel_speed_std: 0.05       # rad/s per wheel (encoder quantisation and bumps)
  no_slip_lateral_std: 0.005  # m/s of sideways axle motion the no-slip constraint tolerates
  gyro_std: 0.0005            # rad/s, board gyro
  gyro_bias_walk: 0.00001     # rad/s per sqrt(s)
  acceleration_std: 20.0      # m/s^2 per sqrt(Hz): process noise of the board centre velocity
  yaw_acceleration_std: 50.0  # rad/s^2 per sqrt(Hz)
  pad_encoder_std: 0.0002     # rad
  pad_acceleration_std: 200.0 # rad/s^2: process noise of the pad rates
  odometry_drift_per_sqrt_metre: 0.01  # m of position random walk per sqrt(m) travelled (wheel wear, slip)

pelvis_filter:
  gyro_std: 0.0005            # rad/s per sample (VectorNav)
  accel_std: 0.01             # m/s^2 per sample
  gyro_bias_walk: 0.00001     # rad/s per sqrt(s)
  accel_bias_walk: 0.001      # m/s^2 per sqrt(s)
  foot_velocity_std: 0.05     # m/s, contact point relative to its pad (encoder noise through J, small slips)
  foot_position_std: 0.05     # m, foot centre relative to its pad pivot
  foot_heading_std: 0.005     # rad, heel-to-toe heading of a loaded foot relative to its pad (encoder noise, twist)
  imu_tilt_std: 0.0002        # rad, roll/pitch of the VectorNav orientation output (its yaw drifts and is not used)
  innovation_gate: 50.0       # chi-square of a 3-D innovation above which it is rejected (slip, bad contact)
  initial_attitude_std: 0.05  # rad
  initial_velocity_std: 0.1   # m/s
  initial_position_std: 0.05  # m
  initial_gyro_bias_std: 0.01 # rad/s
  initial_accel_bias_std: 0.1 # m/s^2

robot:
  imu_position_in_pelvis: [0.03155, 0.0, -0.07996]  # IMU site, pelvis frame, m (axes aligned with the pelvis)
  pelvis_yaw_offset: -1.5707963267948966  # pelvis yaw - board heading in the nominal stance (left foot on the front pad)
  contact_deflection_threshold: 0.01      # rad of |shin| + |heel| spring deflection: foot loaded

start:
  board_pose: [0.0, 0.0, 1.5707963267948966]  # x, y, theta of the board at start (models/snakeboard.xml default)

health:
  stale_timeout: 0.005        # s without a sample (message or wall time) before the status says STALE_INPUT
  max_velocity_std: 5.0       # m/s of pelvis velocity std beyond which the filter is reset (diverged)
