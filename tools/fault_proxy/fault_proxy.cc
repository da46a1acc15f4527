#include "fault_proxy.h"

#include <algorithm>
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
};

}  // namespace

int64_t MessageUtime(const uint8_t* data, int size) {
  if (size < 16) return -1;
  uint64_t v = 0;
  for (int i = 8; i < 16; ++i) v = (v << 8) | data[i];  // LCM integers are big-endian
  return static_cast<int64_t>(v);
}

motor_command_t HeldCommand(const motor_command_t& last, int64_t utime, int64_t sample_seq) {
  motor_command_t held = last;
  if (utime - last.utime >= kRobotInputTimeoutUs) {
    held.mode = motor_command_t::MODE_ZERO;
    for (double& t : held.torque) t = 0.0;
  }
  held.utime = utime;
  held.sample_seq = sample_seq;
  held.command_seq = -1;  // not the controller's
  return held;
}

FaultProxy::FaultProxy(lcm::LCM* lcm, const ProxyOptions& options)
    : lcm_(lcm), options_(options), loss_(options.plan), imu_(options.plan), status_(lcm, "fault_proxy") {
  for (const CounterField& field : kCounterFields) counter_index_.push_back(status_.AddCounter(field.name));
  for (const std::string& channel : options_.relayed_channels)
    lcm_->subscribe(channel, &FaultProxy::OnMessage, this);
  if (options_.hold_commands) lcm_->subscribe(channel::kMotorCommand, &FaultProxy::OnCommand, this);
  status_.SetState(process_status_t::STATE_OK, "relaying");
}

void FaultProxy::OnCommand(const lcm::ReceiveBuffer* buffer, const std::string&) {
  if (received_command_.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) return;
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
  const motor_command_t held = HeldCommand(last_command_, lost_state_.utime, lost_state_.sample_seq);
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
  int64_t delay_us = 0;
  if (IsFaulty(channel)) {
    ++counters_.faulty_received;
    const Decision d = loss_.Decide(MessageUtime(data, size));
    if (d.fate != Fate::kRelay) {
      ++(d.fate == Fate::kRandomLoss ? counters_.lost_random : counters_.lost_blackout);
      if (channel == channel::kRobotState) AnswerLostState(data, size);
      return;
    }
    delay_us = d.delay_us;
  }
  Forward(channel, out, out_size, delay_us);
}

void FaultProxy::Forward(const std::string& channel, const void* data, int size, int64_t delay_us) {
  if (delay_us <= 0) {
    lcm_->publish(options_.prefix + channel, data, static_cast<unsigned>(size));
    ++counters_.relayed;
    return;
  }
  ++counters_.delayed;
  const auto* bytes = static_cast<const uint8_t*>(data);
  queue_.push(Pending{MonotonicMicros() + delay_us, arrivals_++, channel, std::vector<uint8_t>(bytes, bytes + size)});
}

void FaultProxy::ReleaseDue(int64_t now_us) {
  while (!queue_.empty() && queue_.top().release_us <= now_us) {
    const Pending& p = queue_.top();
    lcm_->publish(options_.prefix + p.channel, p.bytes.data(), static_cast<unsigned>(p.bytes.size()));
    ++counters_.relayed;
    queue_.pop();
  }
}

void FaultProxy::UpdateStatus(int64_t now_us) {
  for (size_t i = 0; i < counter_index_.size(); ++i) status_.Set(counter_index_[i], counters_.*kCounterFields[i].value);
  status_.MaybePublish(now_us);
}

int FaultProxy::Run(const volatile std::sig_atomic_t* stop) {
  while (!*stop) {
    // Wait no longer than until the next delayed message is due.
    int timeout_ms = 5;
    if (!queue_.empty()) {
      const int64_t wait_us = queue_.top().release_us - MonotonicMicros();
      timeout_ms = static_cast<int>(std::clamp<int64_t>(wait_us / 1000, 0, 5));
    }
    if (HandleAvailable(lcm_, timeout_ms) < 0) return *stop ? 0 : 1;
    const int64_t now = MonotonicMicros();
    ReleaseDue(now);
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
