#include "csb/lcm_util/status_publisher.h"

#include <time.h>

#include <csb/channels.h>

namespace csb {

StatusPublisher::StatusPublisher(lcm::LCM* lcm, std::string process)
    : lcm_(lcm), channel_(std::string(channel::kStatusPrefix) + process) {
  status_.utime = 0;
  status_.process = std::move(process);
  status_.state = process_status_t::STATE_OK;
  status_.detail = "ok";
  status_.num_counters = 0;
}

int StatusPublisher::AddCounter(const std::string& name) {
  status_.counter_name.push_back(name);
  status_.counter_value.push_back(0);
  status_.num_counters = static_cast<int32_t>(status_.counter_name.size());
  return status_.num_counters - 1;
}

void StatusPublisher::SetState(int8_t state, const char* detail) {
  if (state == status_.state && status_.detail == detail) return;  // compared without allocating
  status_.state = state;
  status_.detail = detail;
}

void StatusPublisher::MaybePublish(int64_t now_us, int64_t period_us, bool force) {
  if (!force && last_publish_us_ >= 0 && now_us - last_publish_us_ < period_us) return;
  last_publish_us_ = now_us;
  status_.utime = now_us;
  lcm_->publish(channel_, &status_);
}

}  // namespace csb
