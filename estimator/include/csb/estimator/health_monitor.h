// Health of the estimator for its status message: stale input (no sample within the timeout, in wall time or in
// message time, or an IMU whose readings froze), diverged filter, or OK. Time arguments are seconds; message times
// are sample utimes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "csb/estimator/frozen_imu_detector.h"

namespace csb::estimator {

enum class Health : int8_t { kOk = 0, kStaleInput = 1, kDiverged = 2 };  // values of process_status_t STATE_*

struct HealthReport {
  Health state = Health::kOk;
  std::string detail;
};

class HealthMonitor {
 public:
  explicit HealthMonitor(double stale_timeout) : timeout_(stale_timeout) {}

  // Called on each accepted sample; wall_time in seconds on any monotonic clock.
  void OnRobotSample(int64_t utime, double wall_time);
  void OnBoardSample(int64_t utime, double wall_time);
  // The IMU part of each robot sample, usable or not (a frozen IMU still reports "good").
  void OnImuReading(int64_t utime, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
    imu_.OnReading(utime, gyro, accel);
  }
  const FrozenImuDetector& imu() const { return imu_; }
  // Health since the previous call. filter_resets is the running count of divergence resets.
  HealthReport Assess(double wall_time, bool filter_healthy, int64_t filter_resets);

 private:
  double timeout_ = 0;
  bool have_robot_ = false, have_board_ = false;
  int64_t robot_utime_ = 0, board_utime_ = 0;
  double robot_wall_ = 0.0, board_wall_ = 0.0;
  double largest_robot_gap_ = 0.0;   // message time, since the last Assess
  int64_t resets_seen_ = 0;
  FrozenImuDetector imu_;
};

}  // namespace csb::estimator
