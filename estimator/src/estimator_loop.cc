#include "csb/estimator/estimator_loop.h"

#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>

namespace csb::estimator {
namespace {

double WallSeconds() { return 1e-6 * static_cast<double>(MonotonicMicros()); }

}  // namespace

EstimatorLoop::EstimatorLoop(lcm::LCM* lcm, const EstimatorConfig& config, const LegKinematics& kinematics,
                             const std::string& input_channel_prefix, int board_every)
    : lcm_(lcm),
      pipeline_(config, kinematics, board_every),
      status_(lcm, "estimator"),
      robot_publisher_(lcm, channel::kRobotState),
      board_publisher_(lcm, channel::kBoardState) {
  counter_.robot_samples = status_.AddCounter("robot_samples");
  counter_.board_samples = status_.AddCounter("board_samples");
  counter_.malformed_robot = status_.AddCounter("malformed_robot_samples");
  counter_.malformed_board = status_.AddCounter("malformed_board_samples");
  counter_.reordered_robot = status_.AddCounter("reordered_robot_samples");
  counter_.reordered_board = status_.AddCounter("reordered_board_samples");
  counter_.rejected_measurements = status_.AddCounter("rejected_measurements");
  counter_.filter_resets = status_.AddCounter("filter_resets");
  counter_.kinematic_updates_skipped = status_.AddCounter("kinematic_updates_skipped");
  counter_.decode_errors = status_.AddCounter("decode_errors");
  counter_.publish_errors = status_.AddCounter("publish_errors");
  counter_.non_finite_outputs = status_.AddCounter("non_finite_outputs");
  counter_.imu_frozen = status_.AddCounter("imu_frozen_detections");
  counter_.imu_frozen_utime = status_.AddCounter("imu_frozen_detected_utime");
  counter_.waited_for_board = status_.AddCounter("robot_samples_waited_for_board");
  counter_.without_board = status_.AddCounter("robot_samples_without_their_board_sample");
  status_.SetState(process_status_t::STATE_STALE_INPUT, "no robot sample yet");
  lcm_->subscribe(input_channel_prefix + channel::kRobotOutput, &EstimatorLoop::OnRobotOutput, this);
  lcm_->subscribe(input_channel_prefix + channel::kBoardSensors, &EstimatorLoop::OnBoardSensors, this);
}

int EstimatorLoop::Run(const volatile std::sig_atomic_t* stop) {
  int rc = 0;
  while (!*stop) {
    if (HandleAvailable(lcm_, 1) < 0) {
      rc = *stop ? 0 : 1;  // a stop signal interrupts the wait
      break;
    }
    UpdateStatus(MonotonicMicros());
  }
  // A final status with the last counters: the detections of the last 100 ms are not lost with the process.
  last_status_us_ = -1;
  UpdateStatus(MonotonicMicros());
  return rc;
}

void EstimatorLoop::OnBoardSensors(const lcm::ReceiveBuffer* buffer, const std::string&) {
  // Robot samples that waited for this board sample are estimated now, in order.
  const double wall = WallSeconds();
  for (bool ready = pipeline_.OnBoardBytes(buffer->data, static_cast<int>(buffer->data_size), wall); ready;
       ready = pipeline_.NextEstimate(wall))
    PublishEstimate();
}

void EstimatorLoop::OnRobotOutput(const lcm::ReceiveBuffer* buffer, const std::string&) {
  const double wall = WallSeconds();
  for (bool ready = pipeline_.OnRobotBytes(buffer->data, static_cast<int>(buffer->data_size), wall); ready;
       ready = pipeline_.NextEstimate(wall))
    PublishEstimate();
}

void EstimatorLoop::PublishEstimate() {
  // The board state first: when its robot state (which the controller ticks on) arrives, the board state of the
  // same sample is already there, whatever the transport and however this process is scheduled between the two.
  if (board_publisher_.Publish(pipeline_.board_out()) < 0) ++publish_errors_;
  if (robot_publisher_.Publish(pipeline_.robot_out()) < 0) ++publish_errors_;
}

void EstimatorLoop::UpdateStatus(int64_t now_us) {
  constexpr int64_t kPeriodUs = 100000;  // status at about 10 Hz
  if (last_status_us_ >= 0 && now_us - last_status_us_ < kPeriodUs) return;
  last_status_us_ = now_us;
  const EstimatorCounters& c = pipeline_.estimator().counters();
  HealthMonitor& health = pipeline_.health();
  status_.Set(counter_.robot_samples, c.robot_samples);
  status_.Set(counter_.board_samples, c.board_samples);
  status_.Set(counter_.malformed_robot, c.malformed_robot_samples);
  status_.Set(counter_.malformed_board, c.malformed_board_samples);
  status_.Set(counter_.reordered_robot, c.reordered_robot_samples);
  status_.Set(counter_.reordered_board, c.reordered_board_samples);
  status_.Set(counter_.rejected_measurements, c.rejected_measurements);
  status_.Set(counter_.filter_resets, c.filter_resets);
  status_.Set(counter_.kinematic_updates_skipped, c.kinematic_updates_skipped);
  status_.Set(counter_.decode_errors, pipeline_.decode_errors());
  status_.Set(counter_.publish_errors, publish_errors_);
  status_.Set(counter_.non_finite_outputs, c.non_finite_outputs + pipeline_.non_finite_outputs());
  status_.Set(counter_.imu_frozen, health.imu().detections());
  status_.Set(counter_.imu_frozen_utime, health.imu().last_detection_utime());
  status_.Set(counter_.waited_for_board, pipeline_.waited_for_board());
  status_.Set(counter_.without_board, pipeline_.without_their_board_sample());
  const HealthReport report =
      health.Assess(1e-6 * static_cast<double>(now_us), pipeline_.estimator().Healthy(), c.filter_resets);
  status_.SetState(static_cast<int8_t>(report.state), report.detail.c_str());
  status_.MaybePublish(now_us, kPeriodUs, true);
}

}  // namespace csb::estimator
