#include "csb/controller/controller_node.h"

#include <cmath>
#include <cstdio>

#include <csb/channels.h>
#include <csb/lcm_util/finite.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/stop_signal.h>

namespace csb::controller {
namespace {

// A sample count this far behind the newest is a restarted robot side (hw_bridge or sim_bridge), not a repeat.
constexpr int64_t kRestartedCountGap = 2000;

}  // namespace

ControllerNode::ControllerNode(lcm::LCM* lcm, const ControllerConfig& config, int8_t initial_mode,
                               const std::string& state_channel_prefix, const NodeTiming& timing)
    : lcm_(lcm),
      config_(config),
      model_(cassie_model::CassieModel::FromUrdfFile(config.urdf_path)),
      balance_(config_, model_),
      safety_(config.safety),
      ride_(config.ride),
      operator_gate_(config.ride.operator_timeout),
      command_pub_(lcm, channel::kMotorCommand),
      debug_pub_(lcm, channel::kControllerDebug),
      status_(lcm, "controller"),
      // Operator commands have variable-length arrays: decoded with counts bounded by the bytes received.
      operator_sub_(lcm, channel::kOperatorCommand, [this](const operator_command_t& c) { OnOperator(c); }),
      mode_(initial_mode),
      timing_(timing),
      pairing_(timing.board_wait_us),
      predictor_(config.delay_compensation) {
  c_ticks_ = status_.AddCounter("ticks");
  c_damping_ = status_.AddCounter("damping_ticks");
  c_qp_fallback_ = status_.AddCounter("qp_iteration_limit");
  c_qp_failed_ = status_.AddCounter("qp_failed");
  c_bad_operator_ = status_.AddCounter("operator_commands_rejected");
  c_undecodable_operator_ = status_.AddCounter("operator_commands_undecodable");
  c_invalid_operator_ = status_.AddCounter("operator_commands_invalid");
  c_stale_operator_ = status_.AddCounter("operator_commands_stale");
  c_reordered_operator_ = status_.AddCounter("operator_commands_out_of_order");
  c_operator_expired_ = status_.AddCounter("operator_command_expired");
  c_tick_overruns_ = status_.AddCounter("tick_over_100us");
  c_max_tick_us_ = status_.AddCounter("max_tick_us");
  c_paired_ = status_.AddCounter("ticks_with_board_of_same_sample");
  c_unpaired_ = status_.AddCounter("ticks_without_board_of_same_sample");
  c_stale_damping_ = status_.AddCounter("stale_state_damping_commands");
  c_repeated_states_ = status_.AddCounter("robot_states_repeated");
  c_answers_resent_ = status_.AddCounter("answers_resent");
  c_operator_on_arrival_ = status_.AddCounter("operator_commands_taken_on_arrival");
  c_operator_dropped_ = status_.AddCounter("operator_commands_dropped_unheld");
  c_horizon_us_ = status_.AddCounter("prediction_horizon_us");
  c_configured_delay_ticks_ = status_.AddCounter("ticks_on_configured_transport_delay");
  FollowHorizonWithRateGain();  // the gains the configured delay asks for, until a state says otherwise
  lcm_->subscribe(state_channel_prefix + channel::kRobotState, &ControllerNode::OnRobotState, this);
  lcm_->subscribe(state_channel_prefix + channel::kBoardState, &ControllerNode::OnBoardState, this);
  state_.q.setZero();
  state_.v.setZero();
  answer_.sample_seq = answer_.command_seq = -1;
}

void ControllerNode::FollowHorizonWithRateGain() {
  balance_.SetPelvisRateGain(config_.gains.dr * RateGainScale(config_.delay_compensation, predictor_.horizon_s()));
  status_.Set(c_horizon_us_, std::llround(1e6 * predictor_.horizon_s()));
  ride_.SetPredictionHorizon(predictor_.horizon_s());
}

void ControllerNode::OnBoardState(const lcm::ReceiveBuffer*, const std::string&, const board_state_t* msg) {
  if (!std::isfinite(msg->theta) || !std::isfinite(msg->psi) || !std::isfinite(msg->thetad)) return;
  pairing_.OnBoardState(*msg);
  TickIfReady(MonotonicMicros(), false);
}

void ControllerNode::OnOperator(const operator_command_t& command) {
  // Taken at the first tick at or after the time it carries (HeldOperatorCommands). One whose time has passed is
  // taken now, on the last tick's clock, as is one stamped beyond the operator timeout (the gate refuses it).
  if (last_sample_seq_ >= 0) {
    const bool passed = command.utime <= last_utime_;
    if (passed || MicrosBetween(last_utime_, command.utime) > config_.ride.operator_timeout * 1e6) {
      if (passed) status_.Increment(c_operator_on_arrival_);
      TakeOperator(command);
      return;
    }
  }
  if (!held_operator_.Hold(command)) status_.Increment(c_operator_dropped_);
}

void ControllerNode::TakeOperator(const operator_command_t& command) {
  const OperatorVerdict verdict = operator_gate_.Check(command);
  switch (verdict) {
    case OperatorVerdict::kAccepted:
      if (command.mode == operator_command_t::MODE_STAND && mode_ != operator_command_t::MODE_STAND)
        safety_.ResetTrip();
      mode_ = command.mode;
      FromMessage(command, &ride_command_);
      ride_.SetCommand(ride_command_, PathOf(command));
      return;
    case OperatorVerdict::kStale:
    case OperatorVerdict::kFromTheFuture:
      status_.Increment(c_stale_operator_);
      break;
    case OperatorVerdict::kOutOfOrder:
      status_.Increment(c_reordered_operator_);
      break;
    default:
      status_.Increment(c_invalid_operator_);
      break;
  }
  status_.Increment(c_bad_operator_);
}

void ControllerNode::OnRobotState(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* msg) {
  const int64_t now = MonotonicMicros();
  // A sample already ticked (a lockstep simulator resends a sample nobody answered in time, and the estimator
  // restamps its last estimate for it) is not ticked again: the ride planner's filters would take one step more
  // than the simulation did. Far older means the robot side restarted its count, which starts afresh.
  if (pairing_.Queued(msg->sample_seq)) {  // waiting for its board state already: the wait goes on
    status_.Increment(c_repeated_states_);
    return;
  }
  if (last_sample_seq_ >= 0 && msg->sample_seq <= last_sample_seq_ &&
      msg->sample_seq > last_sample_seq_ - kRestartedCountGap) {
    status_.Increment(c_repeated_states_);
    // The last sample again: the robot side did not get its answer (lost on a loaded machine) and asks anew; it
    // gets the same answer, not whatever the controller would command by now.
    if (msg->sample_seq == answer_.sample_seq && answer_.command_seq >= 0) {
      command_pub_.Publish(answer_);
      status_.Increment(c_answers_resent_);
    }
    return;
  }
  // Queued behind any still waiting for their board states (a full queue ticks its oldest first).
  while (!pairing_.OnRobotState(*msg, now)) TickOldest();
  TickIfReady(now, false);
}

void ControllerNode::TickOldest() {
  const board_state_t* board = nullptr;
  const robot_state_t& state = pairing_.Take(&board);
  Tick(state, board, pairing_.robot_arrival_us());
}

void ControllerNode::TickIfReady(int64_t now_us, bool clock_may_end_wait) {
  while (pairing_.Ready(now_us, clock_may_end_wait)) TickOldest();
}

void ControllerNode::SetState(int8_t state, const char* detail) { status_.SetState(state, detail); }

void ControllerNode::DampWhileStale(int64_t now_us) {
  const SafetyVerdict idle = safety_.CheckIdle(now_us);
  if (idle != SafetyVerdict::kStale || last_sample_seq_ < 0) return;
  // The robot holds the last torques for 10 ms and then zeroes them; damping is the safer end, commanded at once.
  if (last_stale_damping_us_ >= 0 && now_us - last_stale_damping_us_ < timing_.stale_damping_period_us) return;
  last_stale_damping_us_ = now_us;
  status_.Increment(c_stale_damping_);
  // It answers no sample (seq -1): a lockstep simulator must not take it for the answer to the last one, whose
  // real answer went out before it (if that one was lost, the simulator asks again).
  PublishDamping(-1, last_utime_, idle);
  SetState(process_status_t::STATE_STALE_INPUT, ToString(idle));
}

void ControllerNode::PublishDamping(int64_t sample_seq, int64_t utime, SafetyVerdict why) {
  command_.utime = utime;
  command_.sample_seq = sample_seq;
  command_.command_seq = command_seq_++;
  ToDampingCommand(config_.safety.damping_gain, &command_);
  command_pub_.Publish(command_);
  status_.Increment(c_damping_);
  SetState(process_status_t::STATE_DAMPING, why == SafetyVerdict::kOk ? "operator: damping" : ToString(why));
}

void ControllerNode::Tick(const robot_state_t& measured, const board_state_t* board, int64_t received_us) {
  const int64_t start = MonotonicMicros();
  // The horizon from the transport delay the bridge measured (carried on the state), then the gain it asks for.
  if (predictor_.UpdateHorizon(measured)) FollowHorizonWithRateGain();
  if (config_.delay_compensation.enabled && !predictor_.on_measured_delay())
    status_.Increment(c_configured_delay_ticks_);
  const robot_state_t& s = predictor_.Predict(measured);  // over the delay to the torque (clock and seq kept)
  status_.Increment(c_ticks_);
  status_.Set(c_paired_, pairing_.paired());
  status_.Set(c_unpaired_, pairing_.unpaired());
  const bool have_board = board != nullptr;
  board_ = BoardState{};
  if (have_board) FromMessage(predictor_.Predict(*board), &board_);
  FromMessage(s, &state_);
  state_.psi = board_.psi;
  state_.psi_rate = board_.psid;
  last_stale_damping_us_ = -1;
  last_sample_seq_ = s.sample_seq;
  last_utime_ = s.utime;
  // The operator's commands due at this sample, judged on its clock.
  operator_gate_.OnStateTime(s.utime);
  held_operator_.TakeDue(s.utime, config_.ride.operator_timeout * 1e6,
                         [this](const operator_command_t& c) { TakeOperator(c); });
  const bool expired = operator_gate_.Expired();
  if (expired && !operator_expired_) status_.Increment(c_operator_expired_);  // the ride planner stops riding
  operator_expired_ = expired;
  const SafetyVerdict verdict = safety_.CheckState(state_, received_us);
  if (verdict != SafetyVerdict::kOk || mode_ == operator_command_t::MODE_DAMPING ||
      mode_ == operator_command_t::MODE_IDLE) {
    PublishDamping(s.sample_seq, s.utime, verdict);
    answer_ = command_;
    return;
  }
  ref_.board_heading = board_.theta;
  ref_.board_heading_rate = board_.thetad;
  // In a turn the feet accelerate towards the centre with the board: omega x v (the CoM must follow it).
  ref_.com_acceleration = have_board ? Eigen::Vector3d(-board_.thetad * board_.yd, board_.thetad * board_.xd, 0.0)
                                     : Eigen::Vector3d::Zero();

  const std::array<double, 2> hip_yaw = {state_.q[cassie_model::JointQ(kLeftHipYaw)],
                                         state_.q[cassie_model::JointQ(kRightHipYaw)]};
  // The planner rides on a ride command and, asked to stand on a rolling board, brakes it to rest first.
  ride_.Update(s.utime, have_board, operator_gate_.CommandFresh(), board_, hip_yaw, &ref_, &ride_debug_);
  const bool solved = balance_.Compute(state_, ref_, &out_);
  if (out_.qp_status == qp::QpStatus::kIterationLimit) status_.Increment(c_qp_fallback_);
  if (!solved) status_.Increment(c_qp_failed_);

  command_.utime = s.utime;
  command_.sample_seq = s.sample_seq;
  command_.command_seq = command_seq_++;
  ToTorqueCommand(out_.torque, config_.safety.damping_gain, &command_);
  command_pub_.Publish(command_);
  answer_ = command_;
  SetState(process_status_t::STATE_OK, "balancing");

  const int64_t tick_us = MonotonicMicros() - start;
  if (tick_us > 100) status_.Increment(c_tick_overruns_);
  if (tick_us > status_.Value(c_max_tick_us_)) status_.Set(c_max_tick_us_, tick_us);

  debug_.utime = s.utime;
  debug_.sample_seq = s.sample_seq;
  debug_.mode = mode_;
  ToDebugMessage(out_, ride_debug_, &debug_);
  debug_.tick_time_us = static_cast<double>(tick_us);
  debug_pub_.Publish(debug_);
}

int ControllerNode::Run(double duration_s, const volatile std::sig_atomic_t* stop) {
  const int64_t start = MonotonicMicros();
  while ((duration_s <= 0 || MonotonicMicros() - start < duration_s * 1e6) && !StopRequested(stop)) {
    // Short waits while a robot state waits for its board state or damping is due; otherwise 1 ms.
    const int64_t wait_us = pairing_.waiting() ? timing_.board_wait_us / 4 + 1
                            : last_stale_damping_us_ >= 0 ? timing_.stale_damping_period_us
                                                          : 1000;
    if (HandleAvailableMicros(lcm_, wait_us) < 0) {
      std::fprintf(stderr, "controller: LCM error\n");
      return 3;
    }
    const int64_t now = MonotonicMicros();
    TickIfReady(now, true);  // everything delivered is handled: only now may the clock end a wait
    DampWhileStale(now);
    status_.Set(c_undecodable_operator_, operator_sub_.dropped());
    status_.MaybePublish(now);
  }
  status_.MaybePublish(MonotonicMicros(), 0, true);
  return 0;
}

}  // namespace csb::controller
