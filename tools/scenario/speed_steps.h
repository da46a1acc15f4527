// How a run follows each change of its desired speed: the step from the initial speed at t = 0 and every entry of
// the speed profile. A step has settled at the first time after which the speed stays within the band of the
// desired speed until the step ends (the next change, the fall, or the end of the run); never settled is absent.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace csb::scenario {

struct SpeedStep {
  double start_s = 0, end_s = 0;       // the window of this desired speed, s
  double desired = 0;                  // m/s, signed
  std::optional<double> settle_time_s;  // from start_s; absent when the speed never stayed inside the band
  double worst_error_after_settling = 0;  // m/s, |v - v_d| after the settle time (0 when never settled)
};

class SpeedStepTracker {
 public:
  explicit SpeedStepTracker(double band) : band_(band) {}
  // Samples in time order: t (s), the signed speed (m/s) and the desired speed in force at t.
  void Add(double t, double speed, double desired);
  // Closes the last window at time t (the run's end, or the fall).
  void Finish(double t);
  const std::vector<SpeedStep>& steps() const { return steps_; }
  std::string ToJson() const;

 private:
  double band_ = 0;
  std::vector<SpeedStep> steps_;
  std::optional<double> settled_since_;  // first sample of the current run of samples inside the band
  bool finished_ = false;
};

}  // namespace csb::scenario
