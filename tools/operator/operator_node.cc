#include "operator_node.h"

#include <algorithm>
#include <cmath>

#include "csb/channels.h"
#include "csb/monotonic_clock.h"

namespace csb::operator_radio {
namespace {

const char* DetailOf(const operator_command_t& c, RadioFault fault) {
  if (fault != RadioFault::kNone) return RadioFaultName(fault);
  switch (c.mode) {
    case operator_command_t::MODE_DAMPING: return "radio: damping";
    case operator_command_t::MODE_RIDE: return "radio: ride";
    default: return "radio: stand";
  }
}

}  // namespace

OperatorNode::OperatorNode(lcm::LCM* lcm, const RadioMapConfig& config)
    : lcm_(lcm), config_(config), map_(config), status_(lcm, "operator") {
  published_ = status_.AddCounter("commands_published");
  mode_counter_ = status_.AddCounter("mode");
  speed_counter_ = status_.AddCounter("desired_speed_mm_s");
  signal_losses_ = status_.AddCounter("signal_losses");
  non_finite_ = status_.AddCounter("non_finite_radio_readings");
  silences_ = status_.AddCounter("robot_silences");
  refused_ = status_.AddCounter("refused_rides");
  lcm_->subscribe(channel::kRobotOutput, &OperatorNode::OnRobotOutput, this);
  lcm_->subscribe(channel::kBoardState, &OperatorNode::OnBoardState, this);
}

void OperatorNode::OnRobotOutput(const lcm::ReceiveBuffer*, const std::string&, const robot_output_t* msg) {
  reading_.signal_good = msg->radio_signal_good;
  std::copy(std::begin(msg->radio_channel), std::end(msg->radio_channel), reading_.channel.begin());
  robot_clock_.OnSample(msg->utime, MonotonicMicros());
}

void OperatorNode::OnBoardState(const lcm::ReceiveBuffer*, const std::string&, const board_state_t* msg) {
  if (std::isfinite(msg->x) && std::isfinite(msg->y) && std::isfinite(msg->theta))
    board_ = BoardPose{msg->x, msg->y, msg->theta};
}

void OperatorNode::Tick(int64_t now_us) {
  const double dt = last_tick_us_ < 0 ? 0.0 : (now_us - last_tick_us_) * 1e-6;
  last_tick_us_ = now_us;
  const std::optional<int64_t> arrival = robot_clock_.arrival_us();
  const bool robot_fresh =
      arrival && now_us - *arrival <= static_cast<int64_t>(config_.robot_output_timeout_s * 1e6);
  // Before the robot's first sample there is no clock to stamp with: the map still runs (a silent robot is
  // counted), nothing is published.
  const std::optional<int64_t> utime = robot_clock_.Now(now_us);
  const operator_command_t command = map_.Update(robot_fresh ? &reading_ : nullptr, board_, dt, utime.value_or(0));
  if (utime) Publish(command);
  ShowState(command, now_us);
}

void OperatorNode::Publish(const operator_command_t& command) {
  lcm_->publish(channel::kOperatorCommand, &command);
  status_.Increment(published_);
}

void OperatorNode::ShowState(const operator_command_t& command, int64_t now_us) {
  status_.Set(mode_counter_, command.mode);
  status_.Set(speed_counter_, std::llround(command.desired_speed * 1000.0));
  const RadioMapCounters& c = map_.counters();
  status_.Set(signal_losses_, static_cast<int64_t>(c.signal_losses));
  status_.Set(non_finite_, static_cast<int64_t>(c.non_finite_readings));
  status_.Set(silences_, static_cast<int64_t>(c.robot_silences));
  status_.Set(refused_, static_cast<int64_t>(c.refused_rides));
  status_.SetState(map_.fault() == RadioFault::kNone ? process_status_t::STATE_OK : process_status_t::STATE_STALE_INPUT,
                   DetailOf(command, map_.fault()));
  status_.MaybePublish(now_us);
}

int OperatorNode::Run(const volatile std::sig_atomic_t* stop) {
  const int64_t period_us = static_cast<int64_t>(1e6 / config_.rate_hz);
  int64_t next_us = MonotonicMicros();
  while (!*stop) {
    const int64_t now_us = MonotonicMicros();
    if (now_us >= next_us) {
      Tick(now_us);
      next_us += period_us;
      if (next_us < now_us) next_us = now_us + period_us;  // after a stall: no burst
    }
    const int wait_ms = static_cast<int>(std::clamp<int64_t>((next_us - MonotonicMicros()) / 1000, 0, 100));
    if (lcm_->handleTimeout(wait_ms) < 0 && !*stop) return 3;  // a signal interrupts the wait: not an LCM error
  }
  // Leaving: the robot is told to stand (the controller would stand anyway once the commands stop).
  if (const std::optional<int64_t> utime = robot_clock_.Now(MonotonicMicros())) {
    const operator_command_t stand = StandCommand(*utime);
    lcm_->publish(channel::kOperatorCommand, &stand);
  }
  status_.MaybePublish(MonotonicMicros(), 0, true);
  return 0;
}

}  // namespace csb::operator_radio
