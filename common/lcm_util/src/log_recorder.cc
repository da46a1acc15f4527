#include "csb/lcm_util/log_recorder.h"

#include <cstdio>

#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>

namespace csb {

std::vector<std::string> StackChannels() {
  std::vector<std::string> channels = {channel::kRobotOutput,     channel::kBoardSensors,   channel::kMotorCommand,
                                       channel::kRobotState,      channel::kBoardState,     channel::kOperatorCommand,
                                       channel::kControllerDebug, channel::kGroundTruth};
  for (const char* process : channel::kStackProcesses)
    channels.push_back(std::string(channel::kStatusPrefix) + process);
  return channels;
}

std::unique_ptr<LogRecorder> LogRecorder::Open(lcm::LCM* lcm, const std::string& path,
                                               const std::vector<std::string>& channels, const std::string& others,
                                               std::string* error) {
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "w");
  if (log == nullptr) {
    *error = "cannot write the log '" + path + "'";
    return nullptr;
  }
  // A large buffer: one write per megabyte instead of one per few messages.
  std::setvbuf(log->f, nullptr, _IOFBF, 1 << 20);
  return std::unique_ptr<LogRecorder>(new LogRecorder(lcm, log, channels, others));
}

LogRecorder::LogRecorder(lcm::LCM* lcm, lcm_eventlog_t* log, const std::vector<std::string>& channels,
                         const std::string& others)
    : lcm_(lcm), log_(log), named_(channels.begin(), channels.end()) {
  for (const std::string& c : named_) subscriptions_.push_back(lcm_->subscribe(c, &LogRecorder::OnNamed, this));
  if (!others.empty()) subscriptions_.push_back(lcm_->subscribe(others, &LogRecorder::OnOther, this));
  for (lcm::Subscription* s : subscriptions_)
    if (s != nullptr) s->setQueueCapacity(kRecordingQueueCapacity);
}

LogRecorder::~LogRecorder() {
  for (lcm::Subscription* s : subscriptions_) lcm_->unsubscribe(s);
  lcm_eventlog_destroy(log_);
}

void LogRecorder::OnNamed(const lcm::ReceiveBuffer* rbuf, const std::string& channel) { Write(rbuf, channel); }

// A named channel matches the regex too: it is recorded by its own subscription only.
void LogRecorder::OnOther(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (named_.count(channel) == 0) Write(rbuf, channel);
}

void LogRecorder::Write(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  lcm_eventlog_event_t event{};
  event.eventnum = events_;
  event.timestamp = rbuf->recv_utime;
  event.channellen = static_cast<int32_t>(channel.size());
  event.datalen = static_cast<int32_t>(rbuf->data_size);
  event.channel = const_cast<char*>(channel.c_str());
  event.data = rbuf->data;
  if (lcm_eventlog_write_event(log_, &event) == 0)
    ++events_;
  else
    ++write_errors_;
}

void LogRecorder::FlushIfDue(int64_t now_us) {
  if (now_us - last_flush_us_ < 100000) return;
  last_flush_us_ = now_us;
  std::fflush(log_->f);
}

}  // namespace csb
