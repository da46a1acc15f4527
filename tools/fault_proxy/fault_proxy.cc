#include "fault_proxy.h"

#include <algorithm>
#include <optional>
#include <string>

#include <csb/cassie_robot_input.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>

namespace csb::fault_proxy {
namespace {

// Every counter once, by the name both the status message and the summary give it.
struct CounterField {
  const char* name;
  int64_t ProxyCounters::*value;
};
constexpr CounterField kCounterFields[] = {
    {"received", &ProxyCounters::received},
    {"relayed", &ProxyCounters::relayed},
    {"faulty_received", &ProxyCounters::faulty_received},
    {"lost_random", &ProxyCounters::lost_random},
    {"lost_blackout", &ProxyCounters::lost_blackout},
    {"delayed", &ProxyCounters::delayed},
    {"imu_frozen", &ProxyCounters::imu_frozen},
    {"first_frozen_utime", &ProxyCounters::first_frozen_utime},
    {"undecodable", &ProxyCounters::undecodable},
    {"held_commands", &ProxyCounters::held_commands},
    {"zeroed_commands", &ProxyCounters::zeroed_commands},
    {"delayed_answers", &ProxyCounters::delayed_answers},
    {"resent_samples", &ProxyCounters::resent_samples},
};

}  // namespace

int64_t MessageUtime(const uint8_t* data, int size) {
  if (size < 16) return -1;
  uint64_t v = 0;
  for (int i = 8; i < 16; ++i) v = (v << 8) | data[i];  // LCM integers are big-endian
  return static_cast<int64_t>(v);
}

motor_command_t HeldCommand(const motor_command_t& last, int64_t last_arrival_utime, int64_t utime,
                            int64_t sample_seq) {
  motor_command_t held = last;
  if (utime - last_arrival_utime >= kRobotInputTimeoutUs) {
    held.mode = motor_command_t::MODE_ZERO;
    for (double& t : held.torque) t = 0.0;
    held.utime = utime;
  }
  held.sample_seq = sample_seq;
  held.command_seq = -1;  // not the controller's
  return held;
}

FaultProxy::FaultProxy(lcm::LCM* lcm, const ProxyOptions& options)
    : lcm_(lcm), options_(options), loss_(options.plan), imu_(options.plan), status_(lcm, "fault_proxy") {
  for (const CounterField& field : kCounterFields) counter_index_.push_back(status_.AddCounter(field.name));
  for (const std::string& channel : options_.relayed_channels)
    lcm_->subscribe(channel, &FaultProxy::OnMessage, this);
  if (options_.hold_commands || options_.message_time_delay) lcm_->subscribe(channel::kMotorCommand, &FaultProxy::OnCommand, this);
  status_.SetState(process_status_t::STATE_OK, "relaying");
}

void FaultProxy::OnCommand(const lcm::ReceiveBuffer* buffer, const std::string&) {
  if (received_command_.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) return;
  if (options_.message_time_delay) {
    if (const std::optional<motor_command_t> answer = answers_.OnCommand(received_command_)) {
      ++counters_.delayed_answers;
      lcm_->publish(channel::kMotorCommand, &*answer);
    }
  }
  // Only the controller's commands are remembered, not the held ones this proxy sent (negative command_seq).
  if (received_command_.command_seq < 0) return;
  // And only the first answer to each sample: the controller's damping while its state is stale repeats the last
  // sample_seq, and how many of those a lockstep pause lets through depends on the machine, not on the run.
  if (have_command_ && received_command_.sample_seq <= last_command_.sample_seq) return;
  last_command_ = received_command_;
  have_command_ = true;
}

void FaultProxy::AnswerLostState(const uint8_t* data, int size) {
  if (!options_.hold_commands || !have_command_) return;
  if (lost_state_.decode(data, 0, size) != size) return;
  // The controller's command reaches the robot about when its state was sampled: its timeout counts from there.
  const motor_command_t held =
      HeldCommand(last_command_, last_command_.utime, lost_state_.utime, lost_state_.sample_seq);
  if (held.mode == motor_command_t::MODE_ZERO) {
    ++counters_.zeroed_commands;
  } else {
    ++counters_.held_commands;
  }
  lcm_->publish(channel::kMotorCommand, &held);
}

bool FaultProxy::IsFaulty(const std::string& channel) const {
  return std::find(options_.faulty_channels.begin(), options_.faulty_channels.end(), channel) !=
         options_.faulty_channels.end();
}

void FaultProxy::OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  ++counters_.received;
  const auto* data = static_cast<const uint8_t*>(buffer->data);
  const int size = static_cast<int>(buffer->data_size);
  const void* out = data;
  int out_size = size;
  if (channel == channel::kRobotOutput) {
    if (robot_output_.decode(data, 0, size) != size) {
      ++counters_.undecodable;
      return;
    }
    if (imu_.Apply(&robot_output_)) {
      if (counters_.imu_frozen++ == 0) counters_.first_frozen_utime = robot_output_.utime;
    }
    encode_buffer_.resize(robot_output_.getEncodedSize());
    robot_output_.encode(encode_buffer_.data(), 0, static_cast<int>(encode_buffer_.size()));
    out = encode_buffer_.data();
    out_size = static_cast<int>(encode_buffer_.size());
  }
  if (!IsFaulty(channel)) {
    lcm_->publish(options_.prefix + channel, out, static_cast<unsigned>(out_size));
    ++counters_.relayed;
    return;
  }
  const int64_t utime = MessageUtime(data, size);
  // A lockstep simulator resends a sample whose answer it did not get: the states are not relayed again (they
  // are on their way, or lost), the answer is sent again.
  if (options_.message_time_delay && utime <= last_sample_utime_) {
    if (channel == channel::kRobotState && lost_state_.decode(data, 0, size) == size) {
      ++counters_.resent_samples;
      const bool was_awaiting = answers_.awaiting();  // then the answer is the held command: counted as one
      if (const std::optional<motor_command_t> answer = answers_.OnResend(lost_state_.sample_seq)) {
        if (was_awaiting && !answers_.awaiting()) {
          Answer(*answer);
        } else {
          lcm_->publish(channel::kMotorCommand, &*answer);  // the same answer again
        }
      }
    }
    return;
  }
  ++counters_.faulty_received;
  const Decision d = loss_.Decide(utime);
  const bool robot_state = channel == channel::kRobotState;
  if (robot_state && options_.message_time_delay && lost_state_.decode(data, 0, size) != size) {
    ++counters_.undecodable;
    return;
  }
  if (d.fate != Fate::kRelay) {
    ++(d.fate == Fate::kRandomLoss ? counters_.lost_random : counters_.lost_blackout);
    if (robot_state && !options_.message_time_delay) AnswerLostState(data, size);
  } else if (options_.message_time_delay) {
    Forward(channel, out, out_size, SampleDelay(utime, d.delay_us), utime, robot_state ? lost_state_.sample_seq : -1);
  } else {
    Forward(channel, out, out_size, d.delay_us);
  }
  if (robot_state && options_.message_time_delay) OnMessageTimeSample();
}

int64_t FaultProxy::SampleDelay(int64_t utime, int64_t drawn_delay_us) {
  // The board state and the robot state of one sample travel together: the controller pairs them by sample.
  if (utime != delay_drawn_utime_) delay_drawn_utime_ = utime, delay_drawn_us_ = drawn_delay_us;
  return delay_drawn_us_;
}

void FaultProxy::OnMessageTimeSample() {
  // lost_state_ holds this robot state (decoded in OnMessage), relayed or not: its arrival is the clock.
  last_sample_utime_ = lost_state_.utime;
  const int64_t newest = ReleaseDue(lost_state_.utime);
  if (const std::optional<motor_command_t> answer = answers_.OnSample(lost_state_.sample_seq, lost_state_.utime,
                                                                      newest))
    Answer(*answer);
}

void FaultProxy::Answer(const motor_command_t& answer) {
  ++(answer.mode == motor_command_t::MODE_ZERO ? counters_.zeroed_commands : counters_.held_commands);
  lcm_->publish(channel::kMotorCommand, &answer);
}

void FaultProxy::Forward(const std::string& channel, const void* data, int size, int64_t delay_us, int64_t utime,
                         int64_t robot_seq) {
  if (delay_us <= 0 && !options_.message_time_delay) {
    lcm_->publish(options_.prefix + channel, data, static_cast<unsigned>(size));
    ++counters_.relayed;
    return;
  }
  if (delay_us > 0) ++counters_.delayed;
  const auto* bytes = static_cast<const uint8_t*>(data);
  const int64_t release = (options_.message_time_delay ? utime : MonotonicMicros()) + delay_us;
  queue_.push(Pending{release, arrivals_++, robot_seq, channel, std::vector<uint8_t>(bytes, bytes + size)});
}

int64_t FaultProxy::ReleaseDue(int64_t now) {
  int64_t newest = -1;
  while (!queue_.empty() && queue_.top().release_us <= now) {
    const Pending& p = queue_.top();
    lcm_->publish(options_.prefix + p.channel, p.bytes.data(), static_cast<unsigned>(p.bytes.size()));
    ++counters_.relayed;
    if (p.robot_seq > max_released_robot_seq_) newest = max_released_robot_seq_ = p.robot_seq;
    queue_.pop();
  }
  return newest;
}

void FaultProxy::UpdateStatus(int64_t now_us) {
  for (size_t i = 0; i < counter_index_.size(); ++i) status_.Set(counter_index_[i], counters_.*kCounterFields[i].value);
  status_.MaybePublish(now_us);
}

int FaultProxy::Run(const volatile std::sig_atomic_t* stop) {
  while (!*stop) {
    // Wait no longer than until the next delayed message is due.
    int timeout_ms = 5;
    if (!queue_.empty() && !options_.message_time_delay) {
      const int64_t wait_us = queue_.top().release_us - MonotonicMicros();
      timeout_ms = static_cast<int>(std::clamp<int64_t>(wait_us / 1000, 0, 5));
    }
    if (HandleAvailable(lcm_, timeout_ms) < 0) return *stop ? 0 : 1;
    const int64_t now = MonotonicMicros();
    if (!options_.message_time_delay) ReleaseDue(now);  // else at each sample's arrival
    UpdateStatus(now);
  }
  return 0;
}

std::string FaultProxy::SummaryJson() const {
  std::string json = "{";
  for (const CounterField& field : kCounterFields) {
    if (json.size() > 1) json += ", ";
    json += "\"" + std::string(field.name) + "\": " + std::to_string(counters_.*field.value);
  }
  return json + "}\n";
}

}  // namespace csb::fault_proxy
