// Records LCM messages into a log file in lcm-logger's format (each event stamped with its arrival time), for the
// scenario runner's run.lcmlog and tools/lcm_record.
//
// Over mpudpm a regex subscriber (lcm-logger's ".*") learns which port a channel uses from the channel map its
// publisher broadcasts just before the channel's first message, so it misses the first messages of every
// channel it was not told of. The recorder therefore subscribes to the stack's channels by name (which opens
// their ports at once) and to a regex for anything else, each message recorded once.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

namespace csb {

// Every channel the stack's processes publish, by name: the raw, state, command, debug and truth channels and
// the heartbeats of each process.
std::vector<std::string> StackChannels();

class LogRecorder {
 public:
  // Opens `path` for writing and subscribes to `channels` by name and, unless `others` is empty, to the regex
  // `others` for every other channel. nullptr (and `*error`) when the file cannot be written.
  static std::unique_ptr<LogRecorder> Open(lcm::LCM* lcm, const std::string& path,
                                           const std::vector<std::string>& channels, const std::string& others,
                                           std::string* error);
  ~LogRecorder();
  LogRecorder(const LogRecorder&) = delete;
  LogRecorder& operator=(const LogRecorder&) = delete;

  // Writes what is buffered to the file at most every 100 ms (as lcm-logger), so a run stopped hard loses little.
  void FlushIfDue(int64_t now_us);

  int64_t events() const { return events_; }
  int64_t write_errors() const { return write_errors_; }

 private:
  LogRecorder(lcm::LCM* lcm, lcm_eventlog_t* log, const std::vector<std::string>& channels,
              const std::string& others);
  void OnNamed(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void OnOther(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void Write(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM* lcm_;
  lcm_eventlog_t* log_;
  std::set<std::string> named_;
  std::vector<lcm::Subscription*> subscriptions_;
  int64_t events_ = 0, write_errors_ = 0, last_flush_us_ = 0;
};

}  // namespace csb
