# The bounds a run of a scenario must stay within: the one table the system tests (tests/system) and the campaigns
# (tools/sweep --randomize, campaign.json's within_bounds) both read. Each entry is a metrics.json key (a dotted path
# into lists: speed_steps.1.settle_time_s) with `max`, `min`, `equals`, or `max_key` (below another key's value).
# A key that is null or missing fails its bound (the window it judges never happened). Measured values: in the tests
# that check them (tests/system/test_scenarios.cc, test_riding_envelope.cc, test_loops.cc).
velocity:
  fell: {equals: false}
  qp_failures: {max: 0}
  rise_time_s: {max_key: speed_window_start_s}      # reached before the judged window (the run's last 10 s)
  speed_rms_error_last_10s: {max: 0.04}
  mean_speed_last_10s: {min: 0.45, max: 0.55}       # 0.5 m/s +- 0.05
  lateral_drift_max: {max: 0.25}
circle:
  fell: {equals: false}
  qp_failures: {max: 0}
  heading_rms_error: {max: 0.08}
stop:
  fell: {equals: false}
  qp_failures: {max: 0}
  speed_steps.1.desired: {equals: 0.0}
  speed_steps.1.settle_time_s: {max: 8.0}
# The loops' cases (tests/tools/test_loops.py, specs in tools/scenario/specs/loops/), measured with the shipped gains
# on the default (lossy) board; the errors are 1 s means inside bands of 0.1 m and 0.1 rad (metrics.json's
# loop_error_bands), the speed inside 0.05 m/s (speed_steps).
off_reference:
  fell: {equals: false}
  qp_failures: {max: 0}
  lateral_error_settle_time_s: {max: 6.0}           # 0.3 m off the line: measured 2.85 s
  heading_error_settle_time_s: {max: 8.0}           # 0.3 rad off: measured 4.17 s
  speed_steps.0.settle_time_s: {max: 10.0}          # measured 5.29 s
off_speed:
  fell: {equals: false}
  qp_failures: {max: 0}
  speed_steps.0.settle_time_s: {max: 13.0}          # 0.5 m/s with 0.3 asked: measured 9.52 s
  lateral_error_final: {max: 0.1}
shove_on_path:
  fell: {equals: false}
  qp_failures: {max: 0}
  speed_steps.0.settle_time_s: {max: 13.0}          # shove at 5 s: measured 10.3 s (5.3 s after it)
  path_cross_track_max: {max: 0.1}                  # measured 0.032 m
  lateral_error_final: {max: 0.05}                  # measured 0.024 m
yaw_push:
  fell: {equals: false}
  qp_failures: {max: 0}
  heading_error_peak: {min: 0.03}                   # the push turned the board: measured 0.075 rad
  heading_error_settle_time_s: {max: 0.0}           # and never beyond 0.1 rad
  lateral_error_settle_time_s: {max: 0.0}           # nor the board 0.1 m off the line (measured 0.030 m)
low_friction_patch:
  fell: {equals: false}
  qp_failures: {max: 0}
  speed_steps.0.settle_time_s: {max: 12.0}          # measured 8.7 s (6.1 s at mu 0.35; a fall at mu 0.2)
  lateral_drift_max: {max: 0.1}                     # measured 0.019 m
# The sinusoid's first 4 s with lean, for the mutation check (tests/tools/test_loops.py): the feet inside the cone
# (tests/system/test_scenarios.cc, SinusoidWithLeanStaysInsideTheFrictionCone; measured 0 slips, 3 with lean_max 0).
sinusoid_short:
  fell: {equals: false}
  qp_failures: {max: 0}
  slip_events: {max: 0}
