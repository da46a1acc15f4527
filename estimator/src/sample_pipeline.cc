#include "csb/estimator/sample_pipeline.h"

#include "csb/estimator/lcm_adapters.h"
#include "csb/estimator/state_estimator.h"

namespace csb::estimator {
namespace {

// The robot sample waiting for its board sample came this often (the simulator resends every 200 ms): the board
// sample is not coming with it.
constexpr int kTimesSeenWithoutBoard = 3;

}  // namespace

SamplePipeline::SamplePipeline(const EstimatorConfig& config, const LegKinematics& kinematics, int board_every)
    : estimator_(config, kinematics), health_(config.stale_timeout), board_every_(board_every) {}

bool SamplePipeline::OnBoardBytes(const void* data, int size, double wall_s) {
  if (board_msg_.decode(data, 0, size) < 0) {
    ++decode_errors_;
    return false;
  }
  // A board sample newer than the waiting robot sample: that one's own is lost; it goes first, unpublished (the
  // robot side has moved on).
  if (waiting_ && board_msg_.seq > robot_msg_.seq) {
    waiting_ = false;
    ++without_board_;
    EstimateRobotSample(wall_s);
  }
  FromMessage(board_msg_, &board_sample_);
  const int64_t accepted_before = estimator_.counters().board_samples;
  estimator_.OnBoardSample(board_sample_);
  if (estimator_.counters().board_samples > accepted_before) health_.OnBoardSample(board_sample_.utime, wall_s);
  if (board_msg_.seq > newest_board_seq_) newest_board_seq_ = board_msg_.seq;
  if (!waiting_ || board_msg_.seq != robot_msg_.seq) return false;
  waiting_ = false;
  return EstimateRobotSample(wall_s);
}

bool SamplePipeline::OnRobotBytes(const void* data, int size, double wall_s) {
  if (incoming_msg_.decode(data, 0, size) < 0) {
    ++decode_errors_;
    return false;
  }
  if (waiting_) {
    if (incoming_msg_.seq == robot_msg_.seq) {  // the waiting sample again (a resend): its board sample follows
      if (++times_seen_ < kTimesSeenWithoutBoard) return false;
      waiting_ = false;
      ++without_board_;
      return EstimateRobotSample(wall_s);
    }
    // A newer sample: the waiting one's board sample is lost. Estimated (the filters see every sample), not
    // published: the robot side has moved on.
    waiting_ = false;
    ++without_board_;
    EstimateRobotSample(wall_s);
  }
  robot_msg_ = incoming_msg_;
  if (ExpectsBoardSample(robot_msg_)) {
    waiting_ = true;
    times_seen_ = 1;
    ++waited_for_board_;
    return false;
  }
  return EstimateRobotSample(wall_s);
}

bool SamplePipeline::ExpectsBoardSample(const robot_output_t& m) const {
  return board_every_ > 0 && m.seq % board_every_ == 0 && newest_board_seq_ < m.seq;
}

bool SamplePipeline::EstimateRobotSample(double wall_s) {
  FromMessage(robot_msg_, &robot_sample_);
  health_.OnImuReading(robot_sample_.utime, robot_sample_.gyro, robot_sample_.accel);
  const int64_t accepted_before = estimator_.counters().robot_samples;
  estimator_.OnRobotSample(robot_sample_, &robot_state_, &board_state_);
  if (estimator_.counters().robot_samples > accepted_before) health_.OnRobotSample(robot_sample_.utime, wall_s);
  // Never expected (the estimator holds its last finite estimate), but neither message may carry a NaN on: both
  // estimates are checked, every field, before either is published.
  if (!IsFinite(robot_state_) || !IsFinite(board_state_)) {
    ++non_finite_outputs_;
    return false;
  }
  ToMessage(robot_state_, &robot_out_);
  ToMessage(board_state_, &board_out_);
  return true;
}

}  // namespace csb::estimator
