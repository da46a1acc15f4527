// estimator --from-truth: republishes the simulator's ground_truth_t as robot_state_t and board_state_t, so the
// controller can run on perfect state. Malformed truth messages (counts that do not fit the bytes received,
// undecodable, or non-finite) are counted and dropped.
#pragma once

#include <csignal>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include <csb/board_state_t.hpp>
#include <csb/ground_truth_t.hpp>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/message_publisher.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/robot_state_t.hpp>

namespace csb::estimator {

class TruthRelayLoop {
 public:
  explicit TruthRelayLoop(lcm::LCM* lcm);
  // Returns 0 when stopped by *stop, 1 on an LCM error, 3 when no ground truth arrives within
  // first_message_timeout_s of wall time (with a message on stderr).
  int Run(const volatile std::sig_atomic_t* stop, double first_message_timeout_s);

 private:
  void OnTruth(const ground_truth_t& truth);

  lcm::LCM* lcm_;
  StatusPublisher status_;
  MessagePublisher<robot_state_t> robot_publisher_;
  MessagePublisher<board_state_t> board_publisher_;
  CheckedSubscription<ground_truth_t> truth_sub_;
  robot_state_t robot_out_{};
  board_state_t board_out_{};
  int64_t last_truth_us_ = -1;  // wall time of the last good truth message
  int relayed_counter_ = 0, malformed_counter_ = 0, undecodable_counter_ = 0;
};

}  // namespace csb::estimator
