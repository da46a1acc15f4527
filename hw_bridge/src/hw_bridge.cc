#include "csb/hw_bridge/hw_bridge.h"

#include <poll.h>

#include <algorithm>
#include <ctime>
#include <utility>

#include "csb/channels.h"
#include "csb/monotonic_clock.h"

namespace csb::hw_bridge {
namespace {

int Publish(lcm::LCM* lcm, const char* channel, EncodedMessage encoded) {
  if (encoded.size < 0) return -1;
  return lcm->publish(channel, encoded.data, static_cast<unsigned>(encoded.size));
}

}  // namespace

HwBridge::HwBridge(lcm::LCM* lcm, UdpTransport udp, std::optional<CanTransport> can,
                   const SupervisorConfig& supervisor, const HwBridgeTiming& timing)
    : lcm_(lcm), udp_(std::move(udp)), can_(std::move(can)), cycle_(supervisor), timing_(timing), status_(lcm) {
  lcm_->subscribe(csb::channel::kMotorCommand, &HwBridge::OnCommand, this);
  now_ = MonotonicMicros();
  next_send_ = now_;
  next_status_ = now_;
}

void HwBridge::HandleRobotDatagram(int64_t now) {
  if (!udp_.DrainNewest(robot_datagram_.data(), kRobotDatagramSize)) return;
  last_robot_packet_ = now;
  next_send_ = now + timing_.answer_deadline_us;
  // A sample with a non-finite reading is still the robot's cycle (header accounted, supervisor told, answered at
  // the deadline with the held output) but is not published: the estimator sees its seq missing.
  if (!cycle_.OnRobotDatagram(robot_datagram_.data(), now)) {
    ++counters_.invalid_robot_packets;
    return;
  }
  const int64_t seq = cycle_.latest_sample_seq();
  cycle_.SetTransportDelay(transport_delay_.Measured(seq), transport_delay_.MeanUs(seq));
  if (Publish(lcm_, csb::channel::kRobotOutput, cycle_.EncodeRobotOutput()) != 0) ++counters_.lcm_errors;
  published_[static_cast<size_t>(seq) % kTimedSamples] = {seq, MonotonicMicros(), false};
  ++counters_.robot_outputs;
}

void HwBridge::HandleBoardFrames(int64_t now) {
  if (!can_->Drain(cycle_.mutable_board_decoder(), now, cycle_.mutable_board_sensors())) return;
  if (Publish(lcm_, csb::channel::kBoardSensors, cycle_.EncodeBoardSensors()) != 0) ++counters_.lcm_errors;
  ++counters_.board_samples;
}

void HwBridge::OnCommand(const lcm::ReceiveBuffer*, const std::string&, const csb::motor_command_t* command) {
  const int64_t arrival = MonotonicMicros();
  if (command->sample_seq >= 0) {  // the first command naming a recent sample times that sample's answer
    Published& p = published_[static_cast<size_t>(command->sample_seq) % kTimedSamples];
    if (p.seq == command->sample_seq && !p.answered) {
      p.answered = true;
      latency_.Record(p.at_us, arrival);
      transport_delay_.Record(arrival - p.at_us, cycle_.latest_sample_seq());
    }
  }
  const bool for_newest = command->sample_seq == cycle_.latest_sample_seq();
  if (cycle_.OnCommand(*command, now_)) {
    ++counters_.command_sends;
    SendCommand(arrival);
  } else if (for_newest) {
    ++counters_.late_commands;  // its sample's datagram already went with the held output: held for the next
  }
}

void HwBridge::SendCommand(int64_t now) {
  if (cycle_.latest_sample_seq() >= 0 && now - last_robot_packet_ > timing_.late_answer_us) ++counters_.late_answers;
  cycle_.WriteCommandDatagram(now, command_datagram_.data());
  udp_.Send(command_datagram_.data(), kCommandDatagramSize);
  next_send_ = now + timing_.period_us;
}

// The robot streams when its last sample is at most two periods old: then datagrams go one per sample.
bool HwBridge::RobotStreaming(int64_t now) const {
  return last_robot_packet_ >= 0 && now - last_robot_packet_ < 2 * timing_.period_us;
}

void HwBridge::SendDue(int64_t now) {
  if (RobotStreaming(now)) {
    if (!cycle_.sample_answered()) {
      ++counters_.period_sends;
      cycle_.MarkSampleAnswered();
      SendCommand(now);
    }
    // The next sample moves the deadline; if it never comes, the silent schedule starts two periods after this one.
    next_send_ = last_robot_packet_ + 2 * timing_.period_us;
    return;
  }
  const int64_t scheduled = next_send_;
  const bool late = now - scheduled > timing_.period_us;
  if (late) ++counters_.late_periods;
  ++counters_.period_sends;
  SendCommand(now);
  // Keep the period on its absolute schedule (poll wakes a little late every time); after a long stall restart it
  // from now rather than send a burst.
  if (!late) next_send_ = scheduled + timing_.period_us;
}

void HwBridge::PollOnce() {
  now_ = MonotonicMicros();
  if (now_ >= next_send_) SendDue(now_);
  pollfd fds[3] = {{udp_.fd(), POLLIN, 0}, {lcm_->getFileno(), POLLIN, 0}, {can_ ? can_->fd() : -1, POLLIN, 0}};
  const int64_t wait_us = std::max<int64_t>(0, next_send_ - now_);
  const timespec timeout{static_cast<time_t>(wait_us / 1000000), static_cast<long>((wait_us % 1000000) * 1000)};
  const int ready = ppoll(fds, can_ ? 3 : 2, &timeout, nullptr);  // 0: timeout; < 0: a signal, the caller loops
  now_ = MonotonicMicros();
  if (ready > 0) {
    if (fds[0].revents & POLLIN) HandleRobotDatagram(now_);
    if (fds[1].revents & POLLIN) {
      if (lcm_->handleTimeout(0) < 0) ++counters_.lcm_errors;
    }
    if (can_ && (fds[2].revents & POLLIN)) HandleBoardFrames(now_);
  }
  // Also when nothing comes in: a silent robot must still show in the heartbeat.
  if (now_ >= next_status_) {
    PublishStatus(now_);
    next_status_ = now_ + timing_.status_period_us;
  }
}

int HwBridge::Run(const volatile std::sig_atomic_t* stop) {
  while (!*stop) PollOnce();
  PublishStatus(MonotonicMicros());  // the final counters, for whoever stopped the bridge
  return 0;
}

void HwBridge::PublishStatus(int64_t now) {
  const StatusInputs in{counters_,
                        udp_.counters(),
                        cycle_.header().stats(),
                        cycle_.supervisor().counters(),
                        cycle_.supervisor_mode(),
                        cycle_.board_decoder().counters(),
                        can_ ? can_->counters() : CanTransportCounters{},
                        latency_.Summary(),
                        can_.has_value(),
                        last_robot_packet_ >= 0 && now - last_robot_packet_ <= timing_.robot_silence_us,
                        transport_delay_.MeanUs(cycle_.latest_sample_seq())};
  status_.Publish(in, now);
}

}  // namespace csb::hw_bridge
