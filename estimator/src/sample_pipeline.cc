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
  if (incoming_board_.decode(data, 0, size) < 0) {
    ++decode_errors_;
    return false;
  }
  if (board_every_ <= 0) {  // the board's own clock: taken as it comes
    board_msg_ = incoming_board_;
    ApplyBoardSample(wall_s);
    return false;
  }
  if (boards_.full()) {  // robot samples stopped while board samples go on: the oldest is taken now
    board_msg_ = boards_.front();
    boards_.pop_front();
    ApplyBoardSample(wall_s);
  }
  boards_.push_back(incoming_board_);
  return NextEstimate(wall_s);
}

bool SamplePipeline::OnRobotBytes(const void* data, int size, double wall_s) {
  if (incoming_msg_.decode(data, 0, size) < 0) {
    ++decode_errors_;
    return false;
  }
  if (board_every_ <= 0) {
    robot_msg_ = incoming_msg_;
    return EstimateRobotSample(wall_s);
  }
  QueueRobotSample();
  return NextEstimate(wall_s);
}

void SamplePipeline::QueueRobotSample() {
  if (!robots_.empty() && incoming_msg_.seq == robots_.front().seq) {  // the waiting one again (a resend)
    if (++times_seen_ >= kTimesSeenWithoutBoard) give_up_front_ = true;
    return;
  }
  // Resent while waiting behind another (queued already), or estimated already while others wait: taken once.
  if (QueuedSeq(incoming_msg_.seq) || (!robots_.empty() && incoming_msg_.seq <= last_estimated_seq_)) return;
  if (robots_.empty()) times_seen_ = 1, give_up_front_ = false;
  if (robots_.full()) give_up_front_ = true;  // 16 behind the oldest: its board sample is not coming
  robots_.push_back(incoming_msg_);  // refused when full: taken once the oldest has gone, the simulator resends it
}

bool SamplePipeline::QueuedSeq(int64_t seq) const {
  for (int i = 0; i < robots_.size(); ++i)
    if (robots_.at(i).seq == seq) return true;
  return false;
}

// Takes the queued samples in the order of their seq: board samples up to the oldest robot sample's seq first,
// then that robot sample, unless it waits for its own board sample. A board sample newer than every robot sample
// waits for its robot sample.
bool SamplePipeline::NextEstimate(double wall_s) {
  if (board_every_ <= 0) return false;
  while (true) {
    const bool have_robot = !robots_.empty();
    // A board sample waits for a robot sample of its seq or later: over another socket, the robot samples before it
    // may still be on their way.
    if (!boards_.empty() && have_robot && boards_.front().seq <= robots_.front().seq) {
      board_msg_ = boards_.front();
      boards_.pop_front();
      ApplyBoardSample(wall_s);
      continue;
    }
    if (!have_robot) return false;
    const robot_output_t& front = robots_.front();
    // A newer board sample queued shows the front's own lost (the board channel keeps its order).
    const bool lost = give_up_front_ || !boards_.empty();
    if (ExpectsBoardSample(front)) {
      if (!lost) {
        if (!front_wait_counted_) ++waited_for_board_;
        front_wait_counted_ = true;
        return false;
      }
      ++without_board_;
    }
    robot_msg_ = front;
    robots_.pop_front();
    times_seen_ = 1, give_up_front_ = false, front_wait_counted_ = false;
    last_estimated_seq_ = robot_msg_.seq;
    if (EstimateRobotSample(wall_s)) return true;
  }
}

void SamplePipeline::ApplyBoardSample(double wall_s) {
  FromMessage(board_msg_, &board_sample_);
  const int64_t accepted_before = estimator_.counters().board_samples;
  estimator_.OnBoardSample(board_sample_);
  if (estimator_.counters().board_samples > accepted_before) health_.OnBoardSample(board_sample_.utime, wall_s);
  if (board_msg_.seq > newest_board_seq_) newest_board_seq_ = board_msg_.seq;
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
