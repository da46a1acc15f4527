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
# The loops' cases (tests/system/test_loops.cc, specs in tools/scenario/specs/loops/).
off_reference:
  fell: {equals: false}
  qp_failures: {max: 0}
  lateral_error_settle_time_s: {max: 10.0}          # 0.3 m off the line: inside 0.1 m (1 s mean) by 10 s
  heading_error_settle_time_s: {max: 10.0}          # 0.3 rad off: inside 0.1 rad by 10 s
  speed_steps.0.settle_time_s: {max: 8.0}           # 0.2 m/s below the desired 0.3: inside 0.05 m/s by 8 s
shove_on_path:
  fell: {equals: false}
  qp_failures: {max: 0}
  lateral_error_peak: {min: 0.1}                    # the shove moved the board off the path
  lateral_error_settle_time_s: {max: 14.0}          # shove at 5 s: back inside 0.1 m within 9 s
yaw_push:
  fell: {equals: false}
  qp_failures: {max: 0}
  heading_error_peak: {min: 0.1}                    # the push turned the board
  heading_error_settle_time_s: {max: 12.0}          # push at 6 s: back inside 0.1 rad within 6 s
  lateral_error_settle_time_s: {max: 15.0}
low_friction_patch:
  fell: {equals: false}
  qp_failures: {max: 0}
  speed_steps.0.settle_time_s: {max: 8.0}
  lateral_drift_max: {max: 0.25}
# Short runs of the paper's scenarios for the mutation check (tests/tools/test_loops.py): the sinusoid's first 4 s
# with lean (the feet inside the cone: tests/system/test_scenarios.cc, SinusoidWithLean...), the push's 10 N s at 10 s.
sinusoid_short:
  fell: {equals: false}
  qp_failures: {max: 0}
  slip_events: {max: 0}
push_short:
  fell: {equals: false}
  qp_failures: {max: 0}
  pelvis_height_error_max: {max: 0.06}
  slip_time_s: {max: 0.02}
