#include "csb/estimator/truth_relay_loop.h"

#include <cstdio>

#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>

#include "csb/estimator/lcm_adapters.h"

namespace csb::estimator {

TruthRelayLoop::TruthRelayLoop(lcm::LCM* lcm)
    : lcm_(lcm),
      status_(lcm, "estimator"),
      robot_publisher_(lcm, channel::kRobotState),
      board_publisher_(lcm, channel::kBoardState),
      // Ground truth has variable-length arrays: decoded with counts bounded by the bytes received.
      truth_sub_(lcm, channel::kGroundTruth, [this](const ground_truth_t& t) { OnTruth(t); }) {
  relayed_counter_ = status_.AddCounter("truth_relayed");
  malformed_counter_ = status_.AddCounter("malformed_truth");
  undecodable_counter_ = status_.AddCounter("undecodable_truth");
  status_.SetState(process_status_t::STATE_STALE_INPUT, "waiting for ground truth");
}

int TruthRelayLoop::Run(const volatile std::sig_atomic_t* stop, double first_message_timeout_s) {
  const int64_t start_us = MonotonicMicros();
  while (!*stop) {
    if (HandleAvailable(lcm_, 1) < 0) return *stop ? 0 : 1;  // a stop signal interrupts the wait
    const int64_t now_us = MonotonicMicros();
    if (last_truth_us_ < 0 && now_us - start_us > static_cast<int64_t>(1e6 * first_message_timeout_s)) {
      std::fprintf(stderr,
                   "estimator: --from-truth: no ground truth on %s within %.1f s (is sim_bridge running on the "
                   "same LCM URL?)\n",
                   channel::kGroundTruth, first_message_timeout_s);
      return 3;
    }
    const bool stale = last_truth_us_ < 0 || now_us - last_truth_us_ > 5000;
    status_.SetState(stale ? process_status_t::STATE_STALE_INPUT : process_status_t::STATE_OK,
                     stale ? "no ground truth for 5 ms" : "relaying ground truth");
    status_.Set(undecodable_counter_, truth_sub_.dropped());
    status_.MaybePublish(now_us);
  }
  return 0;
}

void TruthRelayLoop::OnTruth(const ground_truth_t& truth) {
  if (!TruthToStates(truth, &robot_out_, &board_out_)) {
    status_.Increment(malformed_counter_);
    return;
  }
  last_truth_us_ = MonotonicMicros();
  status_.Increment(relayed_counter_);
  board_publisher_.Publish(board_out_);  // the board state first, as the estimator loop does
  robot_publisher_.Publish(robot_out_);
}

}  // namespace csb::estimator
