#include "heartbeat_watch.h"

#include <cstdio>

namespace csb::launch {
namespace {

const char* StateText(int8_t state) {
  switch (state) {
    case process_status_t::STATE_OK: return "ok";
    case process_status_t::STATE_STALE_INPUT: return "stale input";
    case process_status_t::STATE_DIVERGED: return "DIVERGED";
    case process_status_t::STATE_DAMPING: return "damping";
    case process_status_t::STATE_FAULT: return "FAULT";
    default: return "unknown state";
  }
}

}  // namespace

void HeartbeatWatch::Expect(const std::string& process, int64_t started_us) {
  watched_[process] = Watched{};
  watched_[process].started_us = started_us;
}

void HeartbeatWatch::OnStatus(const process_status_t& status, int64_t now_us) {
  const auto it = watched_.find(status.process);
  if (it == watched_.end()) return;  // not one of ours (a teleop, another tool)
  Watched& w = it->second;
  w.changed = w.changed || w.last_us < 0 || w.reported_silent || status.state != w.state || status.detail != w.detail;
  w.last_us = now_us;
  w.reported_silent = false;
  w.state = status.state;
  w.detail = status.detail;
}

std::vector<HeartbeatEvent> HeartbeatWatch::Poll(int64_t now_us) {
  std::vector<HeartbeatEvent> events;
  for (auto& [name, w] : watched_) {
    if (w.changed) {
      events.push_back({name, name + ": " + StateText(w.state) + " (" + w.detail + ")", false});
      w.changed = false;
    }
    const bool never = w.last_us < 0 && now_us - w.started_us > grace_us_;
    const bool stopped = w.last_us >= 0 && now_us - w.last_us > silence_us_;
    if ((never || stopped) && !w.reported_silent) {
      char text[160];
      if (never) {
        std::snprintf(text, sizeof text, "%s: no heartbeat %.1f s after its start", name.c_str(),
                      (now_us - w.started_us) * 1e-6);
      } else {
        std::snprintf(text, sizeof text, "%s: silent for %.1f s", name.c_str(), (now_us - w.last_us) * 1e-6);
      }
      events.push_back({name, text, true});
      w.reported_silent = true;
    }
  }
  return events;
}

bool HeartbeatWatch::AnySilent() const {
  for (const auto& [name, w] : watched_) {
    if (w.reported_silent) return true;
  }
  return false;
}

}  // namespace csb::launch
