// The launcher's view of the stack's heartbeats (STATUS_<process>): each process must be heard within a grace time
// of its start and then at least once a second; state changes are reported once. No I/O: fed by the launcher.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <csb/process_status_t.hpp>

namespace csb::launch {

struct HeartbeatEvent {
  std::string process;
  std::string text;  // what to print: "controller: ok (stand)", "estimator: silent for 1.2 s"
  bool silent = false;
};

class HeartbeatWatch {
 public:
  HeartbeatWatch(int64_t grace_us = 5000000, int64_t silence_us = 1000000)
      : grace_us_(grace_us), silence_us_(silence_us) {}

  void Expect(const std::string& process, int64_t started_us);
  void OnStatus(const process_status_t& status, int64_t now_us);

  // Changes since the last call: state changes, first heartbeats, processes gone silent.
  std::vector<HeartbeatEvent> Poll(int64_t now_us);

  bool AnySilent() const;

 private:
  struct Watched {
    int64_t started_us = 0, last_us = -1;
    int8_t state = -1;
    std::string detail;
    bool reported_silent = false, changed = false;
  };
  int64_t grace_us_ = 0, silence_us_ = 0;
  std::map<std::string, Watched> watched_;
};

}  // namespace csb::launch
