// Subscribes to an LCM channel with a decode that cannot be turned against the process: lcm-gen's decode()
// trusts the array counts inside a message (a 100-byte message claiming 2^31 elements makes it allocate 16 GB) and
// throws on a malformed string, which would escape through LCM's handler. Here each message is size-checked and
// its counts bounded by the bytes actually received before decode() runs, every exception is caught, and every
// refused message is counted. The handler sees only messages that decoded completely.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <csb/ground_truth_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process_status_t.hpp>

namespace csb {

inline constexpr int kMaxMessageBytes = 4 << 20;

// The receive queue of a subscriber that records a run rather than acts on it. LCM keeps 30 messages per
// subscription and drops the newest beyond that; a lockstep simulation is paced by the controller's answers, not by
// a recorder, so a recorder starved of CPU for 15 ms of simulated samples would lose messages. 20000 is ten seconds
// of 2 kHz samples; the queued messages live in LCM's ring buffer, which grows as needed.
inline constexpr int kRecordingQueueCapacity = 20000;

namespace lcm_check {

int32_t ReadInt32(const uint8_t* p);  // LCM's big-endian int32
// Offset just past an LCM string at `offset`, or -1 when it does not fit in `size`.
int SkipString(const uint8_t* data, int size, int offset);

// Whether the array counts of a buffer of this type agree with its size. Types without variable-length arrays
// need no check beyond decode()'s own bounds checks.
template <typename Message>
bool CountsFit(const uint8_t*, int) {
  return true;
}
template <>
bool CountsFit<operator_command_t>(const uint8_t* data, int size);
template <>
bool CountsFit<ground_truth_t>(const uint8_t* data, int size);
template <>
bool CountsFit<process_status_t>(const uint8_t* data, int size);

// lcm-gen's decode (LCM 1.3.1) resizes a variable-length array only when its count is not zero, so a message decoded
// in place over an earlier one keeps the earlier one's elements where its own count is 0: a command without a path
// after one with a path carried the old points with a count of 0, and the controller refused it and every later one
// as inconsistent (a stand or a damping command after a path ride). The arrays are cut to their counts after each
// decode; shrinking never allocates.
template <typename Message>
void FitArraysToCounts(Message*) {}
void FitArraysToCounts(operator_command_t* m);
void FitArraysToCounts(ground_truth_t* m);
void FitArraysToCounts(process_status_t* m);

}  // namespace lcm_check

// Decodes `data` into `msg` when it is a complete, plausible message of this type; never throws. `msg` may hold an
// earlier message: what it holds afterwards is this one alone.
template <typename Message>
bool CheckedDecode(const void* data, int size, Message* msg) {
  if (size <= 0 || size > kMaxMessageBytes) return false;
  if (!lcm_check::CountsFit<Message>(static_cast<const uint8_t*>(data), size)) return false;
  try {
    if (msg->decode(data, 0, size) != size) return false;
  } catch (const std::exception&) {
    return false;
  }
  lcm_check::FitArraysToCounts(msg);
  return true;
}

template <typename Message>
class CheckedSubscription {
 public:
  using Handler = std::function<void(const Message&)>;
  // `queue_capacity` 0 keeps LCM's default (30 messages); see kRecordingQueueCapacity.
  CheckedSubscription(lcm::LCM* lcm, const std::string& channel, Handler handler, int queue_capacity = 0)
      : handler_(std::move(handler)) {
    lcm::Subscription* sub = lcm->subscribe(channel, &CheckedSubscription::OnRaw, this);
    if (sub != nullptr && queue_capacity > 0) sub->setQueueCapacity(queue_capacity);
  }
  CheckedSubscription(const CheckedSubscription&) = delete;
  CheckedSubscription& operator=(const CheckedSubscription&) = delete;
  int64_t dropped() const { return dropped_; }

 private:
  void OnRaw(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (!CheckedDecode(rbuf->data, static_cast<int>(rbuf->data_size), &msg_)) {
      ++dropped_;
      return;
    }
    handler_(msg_);
  }
  Handler handler_;
  Message msg_{};  // decoded into in place: fixed-size types never allocate per message
  int64_t dropped_ = 0;
};

}  // namespace csb
