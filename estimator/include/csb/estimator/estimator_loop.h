// The estimator process loop over LCM: hands each robot output and board sensor message to the SamplePipeline,
// publishes robot_state_t and board_state_t for every robot sample and the status about every 100 ms. Waits with
// handleTimeout, never a bare blocking handle(). No allocation per sample.
#pragma once

#include <csignal>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <csb/board_state_t.hpp>
#include <csb/lcm_util/message_publisher.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/robot_state_t.hpp>

#include "csb/estimator/sample_pipeline.h"

namespace csb::estimator {

class EstimatorLoop {
 public:
  // input_channel_prefix is put before the robot output and board sensor channel names (a fault-injection proxy
  // in between republishes them so); empty in normal use. board_every: see SamplePipeline (0 on the robot).
  EstimatorLoop(lcm::LCM* lcm, const EstimatorConfig& config, const LegKinematics& kinematics,
                const std::string& input_channel_prefix = "", int board_every = 0);
  // Runs until *stop becomes non-zero (a signal handler sets it). Returns 0, or 1 on an LCM error.
  int Run(const volatile std::sig_atomic_t* stop);

 private:
  void OnRobotOutput(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void OnBoardSensors(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void UpdateStatus(int64_t now_us);
  void PublishEstimate();

  lcm::LCM* lcm_;
  SamplePipeline pipeline_;
  StatusPublisher status_;
  MessagePublisher<robot_state_t> robot_publisher_;
  MessagePublisher<board_state_t> board_publisher_;
  int64_t publish_errors_ = 0;
  int64_t last_status_us_ = -1;
  struct CounterIndex {
    int robot_samples, board_samples, malformed_robot, malformed_board, reordered_robot, reordered_board,
        rejected_measurements, filter_resets, kinematic_updates_skipped, decode_errors, publish_errors,
        non_finite_outputs, imu_frozen, imu_frozen_utime, waited_for_board, without_board;
  } counter_;
};

}  // namespace csb::estimator
