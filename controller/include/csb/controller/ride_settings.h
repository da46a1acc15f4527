// Parameters of the riding gaits and outer loops (controller/config/controller.yaml, section ride).
#pragma once

namespace csb::controller {

struct RideSettings {
  double frequency = 0;      // w at rest, rad/s
  double frequency_max = 0;  // w at and above frequency_full_speed, rad/s: thrust grows as w^2 at a given swing
  // w at and above frequency_full_speed while the gait brakes (its thrust against the asked direction), rad/s: a fast
  // braking gait at speed made the rider fall where a slower one did not.
  double brake_frequency_max = 0;
  double frequency_full_speed = 0;  // m/s, |v| from which w = frequency_max (linear in |v| below)
  double amplitude_max = 0;  // rad, |a|, the speed loop's thrust command
  double rotor_amplitude_max = 0;  // rad, pelvis-yaw (rotor) amplitude
  double pad_amplitude_max = 0;  // rad, a_p: the swinging pad turns by 2 a_p about the offset
  // rad, a_p while the gait brakes (the back pad swings, against the motion): the feet hold a harder braking swing
  // than a driving one, and a board running away downhill needs it.
  double brake_pad_amplitude_max = 0;
  double board_yaw_per_rotor = 0;  // the board's heading rocks by this times the rotor's swing (measured in simulation)
  double rotor_acceleration_max = 0;  // rad/s^2, a_r w^2: the rotor's yaw reaction the feet hold on the pads
  double stop_speed = 0;     // m/s: asked for rest and slower than this, the gait stops
  double stand_brake_speed = 0;  // m/s: standing (or without a fresh command) on a board faster than this: brake
  double offset_max = 0;     // rad, |c|
  double offset_rate = 0;    // rad/s, slew limit on c
  double hip_yaw_limit = 0;  // rad, |a| + |c| <= this
  double amplitude_rate = 0;  // rad/s, slew limit on a
  double swing_acceleration_max = 0;  // m/s^2, lateral acceleration of the swinging pad (no-slip limit on its swing),
                                  // derived: swing_budget of the balance budget g * foot_half_length / com_height
                                  // or of the friction budget g * mu, whichever is smaller
  // Share in [0, 1] of the gait's sway the CoM rides out (gait_sway.h); 0: follows the feet.
  double sway_anticipation = 0;
  // Prediction horizons (ms) over which the sway share fades from full to none.
  double sway_fade_horizon_ms[2] = {0.0, 0.0};
  double com_height = 0;     // m, the balance target's (target.com_height): the pendulum of the sway's CoM path
  double kv = 0;             // rad per m/s, speed loop
  double ki_speed = 0;       // rad per m, integral of the speed error (0: eq. 19 as printed)
  double k_heading = 0;      // 1/s: heading rate asked per rad of heading error (eq. 20 scheduled with speed)
  double d_heading = 0;      // heading rate asked per rad/s of heading-rate error
  double steering_speed_min = 0;  // m/s: below this the steering inverts the yaw response of this speed
  double k_lateral = 0, d_lateral = 0;  // 1/s, -: heading correction (k e + d e_rate) / v per lateral error
  double lateral_heading_max = 0;  // rad, largest heading correction of the lateral loop
  double lean_max = 0;       // rad
  double pad_filter_tau = 0;  // s, low-pass of the pad angles for the turn radius
  double pad_slip_tau = 0;   // s, low-pass of the feet's yaw slip on the pads
  double half_axle_distance = 0;  // l, m
  double operator_timeout = 0;  // s of message time without an operator command: back to standing
  bool front_pad_left_leg = false;  // which foot stands on the front pad
};

}  // namespace csb::controller
