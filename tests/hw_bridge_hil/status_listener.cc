#include "status_listener.h"

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <cstring>

#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

namespace csb::hil {

StatusListener::StatusListener(const std::string& netns, const std::string& lcm_url, const std::string& channel)
    : thread_([this, netns, lcm_url, channel] { Listen(netns, lcm_url, channel); }) {}

StatusListener::~StatusListener() {
  stop_ = true;
  thread_.join();
}

void StatusListener::Listen(const std::string& netns, const std::string& lcm_url, const std::string& channel) {
  const int fd = open(("/run/netns/" + netns).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = "cannot join network namespace " + netns + ": " + std::strerror(errno);
    if (fd >= 0) close(fd);
    return;
  }
  close(fd);
  csb::Lcm lcm(lcm_url);
  if (!lcm.good()) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = "cannot open LCM " + lcm_url + " in " + netns;
    return;
  }
  lcm.subscribe(channel, &StatusListener::OnStatus, this);
  while (!stop_) lcm.handleTimeout(50);
}

void StatusListener::OnStatus(const lcm::ReceiveBuffer*, const std::string&, const csb::process_status_t* status) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = *status;
}

std::optional<csb::process_status_t> StatusListener::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

int64_t StatusListener::Counter(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!latest_) return -1;
  for (int i = 0; i < latest_->num_counters; ++i) {
    if (latest_->counter_name[i] == name) return latest_->counter_value[i];
  }
  return -1;
}

std::string StatusListener::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

}  // namespace csb::hil
