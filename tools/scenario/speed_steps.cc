#include "speed_steps.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace csb::scenario {

void SpeedStepTracker::Add(double t, double speed, double desired) {
  if (finished_) return;
  if (steps_.empty() || desired != steps_.back().desired) {
    SpeedStep step;
    step.start_s = step.end_s = t;
    step.desired = desired;
    steps_.push_back(step);
    settled_since_.reset();
  }
  SpeedStep& step = steps_.back();
  step.end_s = t;
  const double error = std::fabs(speed - desired);
  if (error > band_) {
    settled_since_.reset();
    step.settle_time_s.reset();
    step.worst_error_after_settling = 0;
    return;
  }
  if (!settled_since_) settled_since_ = t;
  step.settle_time_s = *settled_since_ - step.start_s;
  step.worst_error_after_settling = std::max(step.worst_error_after_settling, error);
}

void SpeedStepTracker::Finish(double t) {
  if (!steps_.empty()) steps_.back().end_s = std::max(steps_.back().end_s, t);
  finished_ = true;
}

std::string SpeedStepTracker::ToJson() const {
  std::ostringstream o;
  o.precision(6);
  o << "[";
  for (size_t i = 0; i < steps_.size(); ++i) {
    const SpeedStep& s = steps_[i];
    o << (i ? ", " : "") << "{\"start_s\": " << s.start_s << ", \"end_s\": " << s.end_s
      << ", \"desired\": " << s.desired << ", \"settle_time_s\": ";
    if (s.settle_time_s) {
      o << *s.settle_time_s << ", \"worst_error_after_settling\": " << s.worst_error_after_settling;
    } else {
      o << "null, \"worst_error_after_settling\": null";
    }
    o << "}";
  }
  o << "]";
  return o.str();
}

}  // namespace csb::scenario
