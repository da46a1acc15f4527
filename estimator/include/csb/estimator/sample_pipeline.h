// The estimator process's work for each received sample, without LCM: the wire bytes of a robot output or board
// sensor message in, the robot and board state messages out. Decodes into preallocated messages, runs the
// StateEstimator and the health monitor, checks the outputs before they may be published. No allocation per
// sample. EstimatorLoop wires it to LCM; tests drive it directly.
//
// Pairing by sample. On the robot the board's node has its own clock: each sample is taken as it comes. A
// simulator samples the board at robot samples instead (sim_bridge: every second one, with the robot sample's seq)
// and publishes the two on different channels, which a transport with one socket per channel (mpudpm) may deliver
// in either order, and in lockstep several samples may be in flight at once. With `board_every` = N > 0 robot and
// board samples are taken in the order of their seq: a robot sample whose seq is a multiple of N waits (with the
// samples behind it) for the board sample of the same seq, so that no estimate depends on which message came
// first. It waits until that board sample comes, or a newer board sample shows it lost (the board channel keeps its
// order), or the robot sample came three times (the simulator resent it twice without it), or 16 robot samples
// wait behind it; then it is estimated without it. All counted.
#pragma once

#include <cstdint>

#include <csb/board_sensors_t.hpp>
#include <csb/board_state_t.hpp>
#include <csb/robot_output_t.hpp>
#include <csb/robot_state_t.hpp>
#include <csb/fixed_queue.h>

#include "csb/estimator/health_monitor.h"
#include "csb/estimator/state_estimator.h"

namespace csb::estimator {

class SamplePipeline {
 public:
  // board_every: 0, the board sampled on its own clock (the robot); N > 0, a board sample comes with every robot
  // sample whose seq is a multiple of N and carries that seq (a simulator).
  SamplePipeline(const EstimatorConfig& config, const LegKinematics& kinematics, int board_every = 0);

  // wall_s: the receiving clock in seconds, for the health monitor's staleness. An undecodable message is counted.
  // True when robot_out() and board_out() hold the estimate of a robot sample that waited for this board sample;
  // NextEstimate() then gives any further ones.
  bool OnBoardBytes(const void* data, int size, double wall_s);
  // True when robot_out() and board_out() hold the estimate for this sample (or one that waited before it),
  // finite, to be published; false when it waits for its board sample (or is not publishable).
  bool OnRobotBytes(const void* data, int size, double wall_s);
  // Pairing only: the next estimate that became ready with the last message, if any (call until false).
  bool NextEstimate(double wall_s);

  const robot_state_t& robot_out() const { return robot_out_; }
  const board_state_t& board_out() const { return board_out_; }
  const StateEstimator& estimator() const { return estimator_; }
  HealthMonitor& health() { return health_; }
  int64_t decode_errors() const { return decode_errors_; }
  int64_t non_finite_outputs() const { return non_finite_outputs_; }
  // Robot samples that waited for their board sample (board_every > 0), and those estimated without it.
  int64_t waited_for_board() const { return waited_for_board_; }
  int64_t without_their_board_sample() const { return without_board_; }

 private:
  // Estimates robot_msg_; true when the outputs are ready to publish.
  bool EstimateRobotSample(double wall_s);
  void ApplyBoardSample(double wall_s);  // board_msg_
  bool ExpectsBoardSample(const robot_output_t& m) const;
  void QueueRobotSample();  // incoming_msg_, paired mode
  bool QueuedSeq(int64_t seq) const;

  static constexpr int kQueue = 16;

  StateEstimator estimator_;
  HealthMonitor health_;
  int board_every_ = 0;
  robot_output_t robot_msg_{};     // the robot sample being estimated, or the one waiting
  robot_output_t incoming_msg_{};  // a robot sample just decoded
  board_sensors_t board_msg_{};
  RobotSample robot_sample_;
  BoardSample board_sample_;
  RobotState robot_state_;
  BoardState board_state_;
  robot_state_t robot_out_{};
  board_state_t board_out_{};
  // Paired mode: robot and board samples not taken yet, oldest first.
  FixedQueue<robot_output_t, kQueue> robots_;
  FixedQueue<board_sensors_t, kQueue> boards_;
  int times_seen_ = 0;        // how often the oldest waiting robot sample came
  bool give_up_front_ = false;  // the oldest robot sample goes without its board sample
  bool front_wait_counted_ = false;
  board_sensors_t incoming_board_{};
  int64_t last_estimated_seq_ = -1;
  int64_t newest_board_seq_ = -1;
  int64_t decode_errors_ = 0;
  int64_t non_finite_outputs_ = 0;
  int64_t waited_for_board_ = 0, without_board_ = 0;
};

}  // namespace csb::estimator
