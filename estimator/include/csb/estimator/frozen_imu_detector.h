// Detects an IMU that has stopped updating while still reporting "good": a stuck driver, a dead sensor bus or a
// relay repeating its last packet. A live IMU on a robot balancing on a board never gives the same gyro and
// accelerometer readings, to the last bit, many samples in a row (sensor noise alone changes them); a frozen one
// gives nothing else. The pelvis filter fed with a frozen IMU dead-reckons on a constant acceleration and drifts.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace csb::estimator {

// 40 samples: 20 ms at the robot's 2 kHz. An IMU that updates at 200 Hz or faster repeats at most 10 in a row.
inline constexpr int kFrozenImuRepeats = 40;

class FrozenImuDetector {
 public:
  explicit FrozenImuDetector(int repeats_to_detect = kFrozenImuRepeats) : repeats_to_detect_(repeats_to_detect) {}

  // One IMU reading at message time utime. Returns whether the IMU is frozen now.
  bool OnReading(int64_t utime, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel);

  bool frozen() const { return frozen_; }
  int64_t detections() const { return detections_; }                      // freezes seen so far
  int64_t last_detection_utime() const { return last_detection_utime_; }  // when the last was detected; -1 none
  int64_t frozen_since_utime() const { return frozen_since_utime_; }      // its first repeated reading

 private:
  int repeats_to_detect_ = 0;
  bool have_reading_ = false;
  Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero(), accel_ = Eigen::Vector3d::Zero();
  int repeats_ = 0;
  int64_t first_repeat_utime_ = 0;
  bool frozen_ = false;
  int64_t detections_ = 0;
  int64_t last_detection_utime_ = -1;
  int64_t frozen_since_utime_ = -1;
};

}  // namespace csb::estimator
