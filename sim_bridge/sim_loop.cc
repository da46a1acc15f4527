#include "sim_loop.h"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <csb/channels.h>
#include <csb/lcm_util/finite.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/stop_signal.h>

namespace csb {

SimLoop::SimLoop(lcm::LCM* lcm, std::unique_ptr<CassieBoardSim> sim, const SimLoopOptions& options)
    : lcm_(lcm),
      sim_(std::move(sim)),
      options_(options),
      sensors_(options.noise, options.seed),
      delay_((options.noise.enabled ? options.noise.torque_delay_steps : 0) + std::max(0, options.extra_delay_steps)),
      output_pub_(lcm, channel::kRobotOutput),
      board_pub_(lcm, channel::kBoardSensors),
      truth_pub_(lcm, channel::kGroundTruth, 1 << 16),
      status_(lcm, "sim_bridge") {
  torque_delay_steps_ = std::clamp((options.noise.enabled ? options.noise.torque_delay_steps : 0) +
                                       std::max(0, options.extra_delay_steps), 0, TorqueDelayLine::kMaxDelay);
  sensors_.SetBias(options.sensor_bias);
  lockstep_ahead_ = options.lockstep_ahead < 0 ? torque_delay_steps_
                                               : std::min(options.lockstep_ahead, torque_delay_steps_);
  if (options_.lockstep) {
    // Sized once: copying a sample into its slot later reuses the slot's arrays.
    sim_->ReadGroundTruth(&truth_);
    in_flight_.resize(kInFlightSlots);
    for (InFlightSample& slot : in_flight_) slot.truth = truth_;
  }
  c_steps_ = status_.AddCounter("steps");
  c_commands_ = status_.AddCounter("commands");
  c_dropped_ = status_.AddCounter("commands_dropped_invalid");
  c_stale_ = status_.AddCounter("commands_stale");
  c_resends_ = status_.AddCounter("lockstep_resends");
  c_overruns_ = status_.AddCounter("realtime_overruns");
  c_late_ = status_.AddCounter("commands_late");
  c_timeouts_ = status_.AddCounter("command_timeouts");
  c_warnings_ = status_.AddCounter("mujoco_warnings");
  c_binding_releases_ = status_.AddCounter("binding_releases");
  c_repeated_ = status_.AddCounter("commands_repeated");
  c_lost_answers_ = status_.AddCounter("lockstep_lost_answers");
  c_latency_samples_ = status_.AddCounter("latency_samples");
  c_latency_p50_ = status_.AddCounter("latency_p50_us");
  c_latency_p90_ = status_.AddCounter("latency_p90_us");
  c_latency_p99_ = status_.AddCounter("latency_p99_us");
  c_latency_max_ = status_.AddCounter("latency_max_us");
  c_transport_delay_ = status_.AddCounter("transport_delay_us");
  published_seq_.fill(-1);
  lcm_->subscribe(channel::kMotorCommand, &SimLoop::OnCommand, this);
}

void SimLoop::OnCommand(const lcm::ReceiveBuffer*, const std::string&, const motor_command_t* msg) {
  const bool mode_ok = msg->mode == motor_command_t::MODE_TORQUE || msg->mode == motor_command_t::MODE_DAMPING ||
                       msg->mode == motor_command_t::MODE_ZERO;
  if (!mode_ok || !AllFinite(msg->torque) || !AllFinite(msg->damping)) {
    status_.Increment(c_dropped_);
    return;
  }
  const int64_t now = MonotonicMicros();
  NoteAnswered(msg->sample_seq, now);
  if (options_.lockstep) {
    TakeLockstepAnswer(*msg);
    return;
  }
  command_ = *msg;
  have_command_ = true;
  last_command_wall_us_ = now;
  status_.Increment(c_commands_);
}

void SimLoop::TakeLockstepAnswer(const motor_command_t& msg) {
  if (msg.sample_seq >= lockstep_total_steps_) return;  // the last sample: no step follows it
  const bool in_flight = msg.sample_seq >= 0 && msg.sample_seq <= seq_ && msg.sample_seq > seq_ - kInFlightSlots &&
                         Slot(msg.sample_seq).seq == msg.sample_seq;
  if (!in_flight) {  // an answer to a sample long gone, or from the future
    status_.Increment(c_stale_);
    return;
  }
  if (Slot(msg.sample_seq).answered) {
    // A second answer to the same sample (say, the controller's damping after a pause of the loop) would make
    // the step depend on which of the two came first: the first one is the answer, as on the robot.
    status_.Increment(c_repeated_);
    return;
  }
  SetAnswer(msg.sample_seq, msg);
  status_.Increment(c_commands_);
}

void SimLoop::SetAnswer(int64_t seq, const motor_command_t& command) {
  InFlightSample& slot = Slot(seq);
  slot.command = command;
  slot.answered = true;
  newest_answered_ = std::max(newest_answered_, seq);
  while (oldest_unanswered_ <= seq_ && Slot(oldest_unanswered_).answered) ++oldest_unanswered_;
}

bool SimLoop::LockstepStepAllowed() const {
  // Until the first answer the loop waits on sample 0 (the other processes may still be joining); then sample
  // seq_ may be stepped when every sample up to lockstep_ahead_ before it has its answer. The torque acting in
  // that step answered the sample torque_delay_steps_ before it, which is among them.
  if (newest_answered_ < 0) return false;
  return seq_ - oldest_unanswered_ < lockstep_ahead_;
}

void SimLoop::RecoverLockstep() {
  if (newest_answered_ > oldest_unanswered_) {
    // The controller answers in order: a later answer means this sample's state or answer was lost. The robot
    // would go on holding the last command; so does the simulation, and the report counts it.
    SetAnswer(oldest_unanswered_, Slot(oldest_unanswered_ - 1).command);
    status_.Increment(c_lost_answers_);
    return;
  }
  status_.Increment(c_resends_);  // a late subscriber may have missed it
  PublishInFlight(Slot(seq_));
}

void SimLoop::PublishInFlight(const InFlightSample& s) {
  truth_pub_.Publish(s.truth);
  if (s.has_board) board_pub_.Publish(s.board);
  output_pub_.Publish(s.output);
  NotePublished(s.seq, MonotonicMicros());
}

void SimLoop::PublishSample() {
  const bool board_sample = seq_ % kRobotSamplesPerBoardSample == 0;
  sim_->ReadRobotOutput(&output_);
  sim_->ReadGroundTruth(&truth_);
  output_.seq = seq_;
  output_.transport_delay_measured = transport_delay_.Measured(seq_);
  output_.transport_delay_us = std::max(0, transport_delay_.MeanUs(seq_));
  truth_.sample_seq = seq_;
  sensors_.Corrupt(&output_);
  if (board_sample) {
    sim_->ReadBoardSensors(&board_);
    board_.seq = seq_;
    sensors_.Corrupt(&board_);
  }
  // Ground truth first: whoever reacts to the robot output can already compare with it.
  truth_pub_.Publish(truth_);
  if (board_sample) board_pub_.Publish(board_);
  output_pub_.Publish(output_);
  NotePublished(seq_, MonotonicMicros());
  if (!options_.lockstep) return;
  InFlightSample& slot = Slot(seq_);
  slot.seq = seq_;
  slot.answered = false;
  slot.has_board = board_sample;
  slot.output = output_;
  if (board_sample) slot.board = board_;
  slot.truth = truth_;
}

void SimLoop::NotePublished(int64_t seq, int64_t wall_us) {
  // A resent sample counts from its last publication: its first one may have gone out before anyone listened.
  const int slot = static_cast<int>(seq % kLatencySlots);
  published_seq_[slot] = seq;
  published_wall_us_[slot] = wall_us;
  answered_[slot] = false;
}

void SimLoop::NoteAnswered(int64_t seq, int64_t wall_us) {
  if (seq < 0) return;
  const int slot = static_cast<int>(seq % kLatencySlots);
  if (published_seq_[slot] != seq || answered_[slot]) return;
  answered_[slot] = true;
  latency_.Record(wall_us - published_wall_us_[slot]);
  // In lockstep the wall clock says how fast the machine is, not how old the acting state is: that is measured
  // per step in simulated time (ApplyCommandAndStep).
  if (!options_.lockstep) transport_delay_.Record(wall_us - published_wall_us_[slot], seq_);
}

std::array<double, kNumMotors> SimLoop::TorqueOf(const motor_command_t& command,
                                                 const double* motor_velocity) const {
  std::array<double, kNumMotors> torque{};
  for (int i = 0; i < kNumMotors; ++i) {
    switch (command.mode) {
      case motor_command_t::MODE_TORQUE: torque[i] = command.torque[i]; break;
      case motor_command_t::MODE_DAMPING: torque[i] = -command.damping[i] * motor_velocity[i]; break;
      default: torque[i] = 0.0;
    }
  }
  return torque;
}

void SimLoop::ApplyCommandAndStep() {
  if (options_.lockstep) {
    // The torque delay as a look-up: the answer to the sample torque_delay_steps_ ago acts now (nothing before
    // the first samples' answers, as the delay line starts empty).
    const int64_t acting = seq_ - torque_delay_steps_;
    const InFlightSample& slot = Slot(acting < 0 ? 0 : acting);
    sim_->SetMotorTorques(acting < 0 ? std::array<double, kNumMotors>{}
                                     : TorqueOf(slot.command, slot.output.motor_velocity));
    // The age of the state behind it: its sample's time less the time of the state it was computed from (the
    // command's utime; 0 when it answers its own sample, more behind a delaying link or for a held command). A
    // zero-torque command acts on no state.
    if (acting >= 0 && slot.command.mode != motor_command_t::MODE_ZERO)
      transport_delay_.Record(slot.output.utime - slot.command.utime, seq_);
  } else {
    sim_->SetMotorTorques(delay_.Push(have_command_ ? TorqueOf(command_, output_.motor_velocity)
                                                    : std::array<double, kNumMotors>{}));
  }
  const PelvisPush& p = options_.push;
  const bool pushing = p.Active(sim_->time());
  sim_->SetPelvisForce(pushing ? p.force[0] : 0, pushing ? p.force[1] : 0, pushing ? p.force[2] : 0);
  const PelvisPush& tp = options_.torque_push;
  const bool turning = tp.Active(sim_->time());
  sim_->SetPelvisTorque(turning ? tp.force[0] : 0, turning ? tp.force[1] : 0, turning ? tp.force[2] : 0);
  const FrictionWindow& fw = options_.friction_window;
  const bool slippery = fw.start_s >= 0 && sim_->time() >= fw.start_s && sim_->time() < fw.start_s + fw.duration_s;
  if (slippery != in_friction_window_) {
    std::string unused;  // the scene's pads were found at load (the window's friction was checked by main)
    sim_->SetPadFriction(slippery ? fw.mu : options_.pad_friction, &unused);
    in_friction_window_ = slippery;
  }
  sim_->Step();
  if (options_.viewer_snapshot) options_.viewer_snapshot->Offer(sim_->data(), MonotonicMicros());
  ++seq_;
  status_.Increment(c_steps_);
  status_.Set(c_warnings_, sim_->warning_count());
  status_.Set(c_binding_releases_, sim_->bindings().releases());
}

void SimLoop::PublishStatus(bool force) {
  const int64_t now = MonotonicMicros();
  constexpr int64_t kPeriodUs = 100000;
  if (!force && now - last_status_us_ < kPeriodUs) return;
  last_status_us_ = now;
  // The percentiles scan the histogram: at the status rate, not per step.
  status_.Set(c_latency_samples_, latency_.count());
  status_.Set(c_latency_p50_, latency_.Percentile(0.5));
  status_.Set(c_latency_p90_, latency_.Percentile(0.9));
  status_.Set(c_latency_p99_, latency_.Percentile(0.99));
  status_.Set(c_latency_max_, latency_.max_us());
  status_.Set(c_transport_delay_, transport_delay_.MeanUs(seq_));
  status_.MaybePublish(now, kPeriodUs, true);
}

int SimLoop::Run(const volatile std::sig_atomic_t* stop) {
  stop_ = stop;
  int rc = options_.lockstep ? RunLockstep() : RunRealtime();
  PublishStatus(true);
  if (!options_.latency_histogram_path.empty() && !latency_.WriteCsv(options_.latency_histogram_path)) {
    std::fprintf(stderr, "sim_bridge: cannot write the latency histogram to '%s'\n",
                 options_.latency_histogram_path.c_str());
    if (rc == 0) rc = 2;
  }
  std::fprintf(stderr, "sim_bridge: sample-to-command latency over %lld samples: p50 %lld us, p90 %lld us, "
               "p99 %lld us, max %lld us\n", static_cast<long long>(latency_.count()),
               static_cast<long long>(latency_.Percentile(0.5)), static_cast<long long>(latency_.Percentile(0.9)),
               static_cast<long long>(latency_.Percentile(0.99)), static_cast<long long>(latency_.max_us()));
  std::fprintf(stderr, "sim_bridge: %lld steps, %lld commands, %lld invalid, %lld stale, %lld resends, %lld overruns\n",
               static_cast<long long>(status_.Value(c_steps_)), static_cast<long long>(status_.Value(c_commands_)),
               static_cast<long long>(status_.Value(c_dropped_)), static_cast<long long>(status_.Value(c_stale_)),
               static_cast<long long>(status_.Value(c_resends_)), static_cast<long long>(status_.Value(c_overruns_)));
  return rc;
}

int SimLoop::RunLockstep() {
  const int64_t total_steps = std::llround(options_.duration_s / sim_->model()->opt.timestep);
  lockstep_total_steps_ = total_steps;
  int64_t last_progress_us = MonotonicMicros();
  int64_t last_send_us = last_progress_us;
  PublishSample();
  while (sim_->step_count() < total_steps && !StopRequested(stop_)) {
    // A bounded batch: a stream of commands for other samples (a controller damping on a stale state) must not
    // keep the loop from resending the sample nobody answered, nor from giving up. No wait while a step may be
    // taken: the answers on their way are taken as they come.
    if (HandleAvailable(lcm_, LockstepStepAllowed() ? 0 : 5, 64) < 0) {
      std::fprintf(stderr, "sim_bridge: LCM error\n");
      return 3;
    }
    const int64_t now = MonotonicMicros();
    if (LockstepStepAllowed()) {
      ApplyCommandAndStep();
      PublishSample();
      last_progress_us = last_send_us = now;
    } else if (now - last_progress_us > static_cast<int64_t>(options_.lockstep_give_up_s * 1e6)) {
      std::fprintf(stderr, "sim_bridge: no command for sample %lld within %.1f s: is a controller running?\n",
                   static_cast<long long>(oldest_unanswered_), options_.lockstep_give_up_s);
      return 4;
    } else if (now - last_send_us > options_.lockstep_resend_ms * 1000) {
      RecoverLockstep();
      last_send_us = now;
    }
    PublishStatus(false);
  }
  // The samples stepped ahead of their answers get them before the run ends, so that every step's answer is
  // taken and counted as with one step per answer (bounded: a controller gone by now is not waited for).
  const int64_t drain_until = MonotonicMicros() + options_.lockstep_resend_ms * 1000;
  while (oldest_unanswered_ < seq_ && !StopRequested(stop_) && MonotonicMicros() < drain_until) {
    if (HandleAvailable(lcm_, 5, 64) < 0) return 3;
  }
  return 0;
}

int SimLoop::RunRealtime() {
  const int64_t period_ns = std::llround(sim_->model()->opt.timestep * 1e9);
  const int64_t total_steps = std::llround(options_.duration_s / sim_->model()->opt.timestep);
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  PublishSample();
  while (sim_->step_count() < total_steps && !StopRequested(stop_)) {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1000000000) next.tv_nsec -= 1000000000, ++next.tv_sec;
    if (HandleAvailable(lcm_, 0) < 0) return 3;
    if (have_command_ && MonotonicMicros() - last_command_wall_us_ > options_.realtime_command_timeout_us) {
      have_command_ = false;  // the robot zeroes its inputs 10 ms after the last command
      status_.Increment(c_timeouts_);
    }
    // The controller's deadline: its answer to the sample published one period ago, before this step.
    if (!have_command_ || command_.sample_seq != seq_) status_.Increment(c_late_);
    ApplyCommandAndStep();
    PublishSample();
    PublishStatus(false);
    timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t late_ns = (now.tv_sec - next.tv_sec) * 1000000000LL + (now.tv_nsec - next.tv_nsec);
    if (late_ns > 0) {
      status_.Increment(c_overruns_);
      if (late_ns > 10 * period_ns) next = now;  // do not try to catch up a long stall step by step
    } else if (SleepHandlingMessages(next) < 0) {
      return 3;
    }
  }
  return 0;
}

int SimLoop::SleepHandlingMessages(const timespec& until) {
  while (true) {
    timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t remaining_ns = (until.tv_sec - now.tv_sec) * 1000000000LL + (until.tv_nsec - now.tv_nsec);
    if (remaining_ns <= 0) return 0;
    const timespec timeout{static_cast<time_t>(remaining_ns / 1000000000LL),
                           static_cast<long>(remaining_ns % 1000000000LL)};
    pollfd lcm_fd{lcm_->getFileno(), POLLIN, 0};
    const int ready = ppoll(&lcm_fd, 1, &timeout, nullptr);
    if (ready == 0) return 0;
    if (ready > 0 && (lcm_fd.revents & POLLIN) && lcm_->handleTimeout(0) < 0) return -1;
    if (StopRequested(stop_)) return 0;  // ready < 0: a signal; unless it asks to stop, wait out the period
  }
}

}  // namespace csb
