#include "csb/controller/ride_planner.h"

#include <algorithm>
#include <cmath>

#include <csb/cassie_joints.h>
#include <csb/geometry.h>
#include <csb/snakeboard/turning.h>

namespace csb::controller {
namespace {

// The hip-yaw references stop about 0.013 rad inside the joint's range (csb::kHipYawRange, 0.3927 rad), so that a
// reference at the clamp does not drive the joint onto its stop.
constexpr double kHipYawReferenceLimit = 0.38;  // rad
static_assert(kHipYawReferenceLimit < kHipYawRange);
constexpr double kMaxPadSlip = 0.3;    // rad: beyond this the pad reading is not believed
// On a path: the desired speed falls as sqrt(2 a d) over the last metres, so the board stops at the end.
constexpr double kPathStopDeceleration = 0.08;  // m/s^2
// The curvature feedforward looks this far ahead of the board (beyond the half period the means lag): the pads'
// slew and the board's response to a steering change.
constexpr double kSteeringLead = 0.3;  // s

}  // namespace

// No-slip limit of the swinging pad's half swing: the pad swings by 2a about the steering offset, which swings the
// curvature by tan(2a) / 2l and the feet's lateral acceleration by v^2 tan(2a) / 2l, at the gait frequency (too
// fast to lean into). That must stay inside the budget of swing_acceleration_max.
double RidePlanner::NoSlipAmplitude(double speed, double budget) const {
  const double v2 = speed * speed;
  if (v2 < 1e-6) return s_.amplitude_max;
  return 0.5 * std::atan(2.0 * s_.half_axle_distance * budget / v2);
}

// The lateral budget left to the gait's swing in a turn: the feet carry the turn's own lateral acceleration v^2
// kappa (kappa = tan(c) / l from the steering offset) as well; the lean tilts the CoM into the steady turn, but the
// steering changes faster than the lean follows, so the gait gives way to the turn.
double RidePlanner::SwingBudget(double speed, double c) const {
  const double turn = speed * speed * std::fabs(std::tan(c)) / s_.half_axle_distance;
  return std::max(0.0, s_.swing_acceleration_max - turn);
}

// Thrust of the drive gait grows as w^2 at a given swing (simplified model, docs/controller.md), while the swing's
// lateral acceleration does not depend on w: at speed, where the swing is limited, the gait goes faster.
double RidePlanner::Frequency(double speed, bool braking) const {
  const double ramp = std::min(1.0, std::fabs(speed) / s_.frequency_full_speed);
  const double top = braking ? std::min(s_.frequency_max, s_.brake_frequency_max) : s_.frequency_max;
  return s_.frequency + (top - s_.frequency) * ramp;
}

// Not the measured speed's sign alone: a board jittering back and forth near rest on slipping feet is not braked.
bool RidePlanner::Brakes(double desired_speed, double speed, bool speed_loop) const {
  const double asked = std::fabs(desired_speed) > 1e-3 ? desired_speed : speed;
  return speed_loop && amplitude_ * asked < 0.0;
}

// The board's heading (unwrapped), its lateral position and their references, each averaged over one period.
void RidePlanner::AverageOverCycle(const BoardState& b, double dt, bool braking) {
  // Until the operator has spoken, the references are the board's own state: no error to act on.
  const double theta_d = have_cmd_ ? cmd_.desired_heading : b.theta;
  const double lateral_d = have_cmd_ ? cmd_.desired_lateral : b.x;
  if (!have_heading_) {
    theta_unwrapped_ = last_theta_ = b.theta;
    theta_d_unwrapped_ = last_theta_d_ = theta_d;
    have_heading_ = true;
  }
  theta_unwrapped_ += WrapAngle(b.theta - last_theta_);
  last_theta_ = b.theta;
  // The reference is unwrapped next to the heading, so that a turn of many revolutions compares like with like.
  theta_d_unwrapped_ += WrapAngle(theta_d - last_theta_d_);
  last_theta_d_ = theta_d;
  if (dt <= 0) return;
  const int window = static_cast<int>(std::lround(2.0 * M_PI / Frequency(b.speed, braking) / dt));
  heading_.Push(theta_unwrapped_, window, dt);
  heading_d_.Push(theta_d_unwrapped_, window, dt);
  lateral_.Push(b.x, window, dt);
  lateral_d_.Push(lateral_d, window, dt);
  position_y_.Push(b.y, window, dt);
  speed_ = b.speed;
}

// The means stand for the middle of the last gait period: the board is projected onto the path from there, and the
// curvature ahead is read half a period plus the steering's lead further on.
void RidePlanner::PathErrors(double* heading_error, double* rate_error, double* lateral_term, double* curvature_ff) {
  const double period = 2.0 * M_PI / s_.frequency;
  tracking_ = path_.Track(lateral_.mean(), position_y_.mean(), lateral_.rate(), position_y_.rate(),
                          speed_ * (0.5 * period + kSteeringLead));
  *heading_error = WrapAngle(heading_.mean() - tracking_.heading);
  *rate_error = heading_.rate() - tracking_.curvature * speed_;
  // Left of the path (e > 0): turn right, as on the paper's x_d(y). Not yet divided by the speed (Offset does).
  *lateral_term = s_.k_lateral * tracking_.cross_track + s_.d_lateral * tracking_.cross_track_rate;
  *curvature_ff = tracking_.curvature_ahead;
}

double RidePlanner::DesiredSpeed() const {
  if (!path_.active() || path_.path().closed()) return cmd_.desired_speed;
  return PathFollower::StopSpeed(cmd_.desired_speed, tracking_.remaining, kPathStopDeceleration);
}

// The steering offset c: eq. 20 on the heading; with the lateral loop on, the desired heading is bent towards the
// desired lateral position (x_d along world x, the paper's X-Y controller) before the heading loop. The offset is
// slew-limited: the pads turn the wheel axles, and a step in c at speed is a step in the feet's lateral force.
double RidePlanner::Offset(const BoardState& b, double dt, bool active) {
  double c = 0.0;
  if (active && path_.active()) {
    double heading_error = 0, rate_error = 0, lateral_term = 0, curvature = 0;
    PathErrors(&heading_error, &rate_error, &lateral_term, &curvature);
    // As the heading loop below: a rate asked (the path's curvature at the speed, plus eq. 20's correction), turned
    // into the steering by the board's response at the speed; the feedforward alone is tan(c) / l = kappa.
    const double v =
        b.speed >= 0 ? std::max(b.speed, s_.steering_speed_min) : std::min(b.speed, -s_.steering_speed_min);
    // As on a line below, the board closes on the path at v sin(heading error): the cross-track correction divided
    // by the speed keeps the loop's bandwidth (k_lateral) at every speed. Undivided, it was v k_lateral, 0.15 1/s at
    // 0.3 m/s, too slow against the gait's own sideways creep (the board rode 0.08 m off a straight path).
    lateral_term = std::clamp(lateral_term / v, -s_.lateral_heading_max, s_.lateral_heading_max);
    const double rate = curvature * v - s_.k_heading * (heading_error + lateral_term) - s_.d_heading * rate_error;
    c = std::atan(s_.half_axle_distance * rate / v);
  } else if (active && (cmd_.heading_loop || cmd_.lateral_loop)) {
    double heading_error = heading_.mean() - heading_d_.mean();
    const double rate_error = heading_.rate() - heading_d_.rate();
    const double v =
        b.speed >= 0 ? std::max(b.speed, s_.steering_speed_min) : std::min(b.speed, -s_.steering_speed_min);
    if (cmd_.lateral_loop) {
      // Signed distance of the board to the left of the desired path (direction desired_heading).
      const double nx = -std::sin(cmd_.desired_heading);
      const double e = nx * (lateral_.mean() - lateral_d_.mean());
      const double e_rate = nx * (lateral_.rate() - lateral_d_.rate());
      // The board closes on the path at v sin(heading error): the correction is divided by the signed speed, so the
      // lateral loop keeps its bandwidth (k_lateral, 1/s) at every speed and backwards too.
      heading_error += std::clamp((s_.k_lateral * e + s_.d_lateral * e_rate) / v, -s_.lateral_heading_max,
                                  s_.lateral_heading_max);  // left of the path: turn right
    }
    // The steering turns the board at thetad = v tan(c) / l (front pad +c, back pad -c): the heading loop asks for
    // a rate (the feed-forward plus eq. 20's correction) and inverts that response at the signed speed, so its
    // bandwidth is the same at every speed and the loop turns the right way when the board rolls backwards.
    const double rate = cmd_.desired_heading_rate - s_.k_heading * heading_error - s_.d_heading * rate_error;
    c = std::atan(s_.half_axle_distance * rate / v);
  }
  c = std::clamp(c, -s_.offset_max, s_.offset_max);
  offset_ += std::clamp(c - offset_, -s_.offset_rate * dt, s_.offset_rate * dt);
  return offset_;
}

// The CoM's share of the sway, faded out linearly between the two horizons of sway_fade_horizon_ms: ridden out at
// the robot's own 3.5 ms (the circle's heading RMS 0.052 rad against 0.101 with the CoM following the feet), it made
// the rider fall with 3 ms more (at full and at half share), where following the feet rides on.
double RidePlanner::SwayShare() const {
  const double h = 1e3 * horizon_s_, lo = s_.sway_fade_horizon_ms[0], hi = s_.sway_fade_horizon_ms[1];
  const double fade = h <= lo ? 1.0 : (h >= hi ? 0.0 : (hi - h) / (hi - lo));
  return s_.sway_anticipation * fade;
}

// The drive gait for a signed thrust command a. The rotor swings by |a| (up to its own limit), and one pad swings in
// phase with it by 2 a_p: the front pad for forward thrust, the back pad for backward thrust (braking when rolling
// forward). In the simplified model the swinging pad and the rotor in phase push the board towards that pad
// whatever its speed, at a rate growing with a_r a_p w^2; a negative amplitude of the forward gait would be only
// the same gait half a period later. The pad's half swing a_p is held to the no-slip limit, the rotor to the
// hip-yaw range left by the steering; past the pad's limit the thrust keeps growing through the rotor.
RidePlanner::Gait RidePlanner::ShapeGait(double a, double c, double speed, double w, bool braking) const {
  const double room = std::max(0.0, s_.hip_yaw_limit - std::fabs(c));
  Gait g;
  // The rotor's yaw reaction reaches the board through the feet's grip on the pads: its angular acceleration
  // a_r w^2 is what the feet must hold without turning on the pads.
  // At speed the rotor's reaction also rocks the board's heading, by about board_yaw_per_rotor a_r, which sways its
  // path sideways at v times that rocking's rate: v w board_yaw_per_rotor a_r, held to the same budget as the pad's
  // swing.
  const double budget = SwingBudget(speed, c);
  const double rocking_limit = budget / (s_.board_yaw_per_rotor * w * std::max(std::fabs(speed), 1e-3));
  g.rotor = std::min({std::fabs(a), s_.rotor_amplitude_max, room, s_.rotor_acceleration_max / (w * w), rocking_limit});
  // Hips: the swinging pad's leg turns by 2 a_p - a_r, the other leg by -a_r (its pad stays at the offset).
  const double pad_limit = braking ? s_.brake_pad_amplitude_max : s_.pad_amplitude_max;
  const double pad_max = std::max(0.0, std::min({NoSlipAmplitude(speed, budget), pad_limit, 0.5 * (room + g.rotor)}));
  g.pad = std::clamp(a, -pad_max, pad_max);
  const double swing = 2.0 * std::fabs(g.pad) - g.rotor;
  if (a >= 0) {
    g.front = swing, g.back = -g.rotor;
  } else {
    g.front = -g.rotor, g.back = swing;
  }
  return g;
}

void RidePlanner::Update(int64_t utime, bool riding, bool command_fresh, const BoardState& b,
                         const std::array<double, 2>& hip_yaw, BalanceReference* ref, RideDebug* debug) {
  const double dt = last_utime_ < 0 ? 0.0 : std::clamp((utime - last_utime_) * 1e-6, 0.0, 0.01);
  last_utime_ = utime;
  const bool ride = riding && command_fresh && have_cmd_ && cmd_.ride;
  // Asked to stand, or left without a fresh command, on a rolling board (after a ride, or pushed): brake to rest
  // first, straight ahead, then stand. Hysteresis: braking starts above stand_brake_speed, ends below stop_speed.
  if (ride || !riding) {
    braking_to_rest_ = false;
  } else if (std::fabs(b.speed) > s_.stand_brake_speed) {
    braking_to_rest_ = true;
  } else if (std::fabs(b.speed) < s_.stop_speed) {
    braking_to_rest_ = false;
  }
  const bool speed_loop = (ride && cmd_.speed_loop) || braking_to_rest_;
  const double desired_speed = ride ? DesiredSpeed() : 0.0;

  AverageOverCycle(b, dt, Brakes(desired_speed, b.speed, speed_loop));
  const double c = Offset(b, dt, ride);  // inactive: back to straight at the slew rate
  double a_target = 0.0;
  // Without the speed loop the gait stops and the board coasts on its momentum; the steering goes on.
  if (speed_loop) {
    // Eq. 19 with an integral of the speed error: the proportional law alone settles below the command, where
    // the gait's thrust balances the rolling losses. The integral only winds while the command is not limited.
    const double error = b.speed - desired_speed;
    const double proportional = -s_.kv * error;
    if (std::fabs(proportional + speed_integral_) < s_.amplitude_max) speed_integral_ -= s_.ki_speed * error * dt;
    a_target = proportional + speed_integral_;
    // Asked for rest and at rest: the gait stops (a dithering gait would only push the board about).
    if (std::fabs(desired_speed) < 1e-3 && std::fabs(b.speed) < s_.stop_speed) a_target = speed_integral_ = 0.0;
  } else {
    speed_integral_ = 0.0;
  }
  a_target = std::clamp(a_target, -s_.amplitude_max, s_.amplitude_max);
  amplitude_ += std::clamp(a_target - amplitude_, -s_.amplitude_rate * dt, s_.amplitude_rate * dt);
  const bool braking = Brakes(desired_speed, b.speed, speed_loop);
  const double w = Frequency(b.speed, braking);
  phase_ = std::fmod(phase_ + w * dt, 2.0 * M_PI);
  const Gait gait = ShapeGait(amplitude_, c, b.speed, w, braking);
  sway_.Update(Eigen::Vector2d(b.xd, b.yd), phase_, w, dt);
  const SwayReference sway = sway_.Reference(s_.com_height, kGravity, SwayShare());
  ref->sway_offset = sway.offset;
  ref->sway_velocity = sway.velocity;
  ref->sway_acceleration = sway.acceleration;

  const double sn = std::sin(phase_), cs = std::cos(phase_);
  ref->psi = gait.rotor * sn;
  ref->psi_rate = gait.rotor * w * cs;
  const int front = s_.front_pad_left_leg ? 0 : 1, back = 1 - front;
  // The pads follow the feet only while the feet do not turn on them. The board measures the pads, so the slip
  // of each foot (pad angle - psi - hip yaw) is known: the hip turns further by it, and the pad gets its angle.
  const double slip_alpha = dt > 0 ? dt / (s_.pad_slip_tau + dt) : 0.0;
  const double phi[2] = {front == 0 ? b.phi_f : b.phi_b, front == 0 ? b.phi_b : b.phi_f};
  for (int leg = 0; leg < 2; ++leg) {
    const double slip = ride ? phi[leg] - b.psi - hip_yaw[leg] : 0.0;
    pad_slip_[leg] += slip_alpha * (std::clamp(slip, -kMaxPadSlip, kMaxPadSlip) - pad_slip_[leg]);
  }
  ref->hip_yaw[front] = std::clamp(c + gait.front * sn - pad_slip_[front], -kHipYawReferenceLimit,
                                 kHipYawReferenceLimit);
  ref->hip_yaw[back] = std::clamp(-c + gait.back * sn - pad_slip_[back], -kHipYawReferenceLimit,
                                  kHipYawReferenceLimit);
  ref->hip_yaw_rate[front] = gait.front * w * cs;
  ref->hip_yaw_rate[back] = gait.back * w * cs;

  // Lean (eqs. 21-23): theta_l = atan(v^2 / (g R)), R from the pad angles (eq. 22). The measured pads swing by 2a
  // every cycle around the steering offset, and the measured turn lags the steering by the board's response, so
  // the lean uses the mean pad angles the gait commands (front +c, back -c: 1/R = tan(c) / l): it leans as the
  // board starts to turn, not half a gait period later. Nearly stopped, the low-passed measured pads stand in.
  const double alpha = dt > 0 ? dt / (s_.pad_filter_tau + dt) : 0.0;
  phi_b_filtered_ += alpha * (b.phi_b - phi_b_filtered_);
  phi_f_filtered_ += alpha * (b.phi_f - phi_f_filtered_);
  const snakeboard::TurnGeometry turn = snakeboard::Turn(phi_b_filtered_, phi_f_filtered_, s_.half_axle_distance);
  const double curvature =
      b.speed > 0.1 ? std::tan(c) / s_.half_axle_distance : (turn.valid ? turn.curvature : 0.0);
  const bool lean = ride && cmd_.lean;
  ref->lean = lean ? std::clamp(snakeboard::LeanAngle(b.speed, curvature, kGravity), -s_.lean_max, s_.lean_max) : 0.0;

  debug->phase = phase_;
  debug->amplitude = amplitude_;
  debug->rotor_amplitude = gait.rotor;
  debug->pad_amplitude = gait.pad;
  debug->frequency = w;
  debug->offset = c;
  debug->lean = ref->lean;
  debug->curvature = curvature;
}

}  // namespace csb::controller
