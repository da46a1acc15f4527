// Pairs each robot state with the board state of the same sample (sample_seq), so that a tick never depends on
// which of the two messages the transport delivered first. The estimator publishes both for every robot sample;
// over one multicast socket they arrive in publishing order, over one socket per channel (mpudpm) in any order,
// and a fault proxy may lose either. A robot state waits for its board state until that arrives, a newer
// message shows it lost, or `board_wait_us` of wall time passed; it is then ticked with the newest older board
// state and counted as unpaired. Only a board state that never comes makes the wait time out, so lockstep
// results do not depend on the machine's speed.
#pragma once

#include <cstdint>

#include <csb/board_state_t.hpp>
#include <csb/robot_state_t.hpp>

namespace csb::controller {

class SamplePairing {
 public:
  explicit SamplePairing(int64_t board_wait_us) : board_wait_us_(board_wait_us) {}

  // A robot state arrived at wall time now_us. A robot state still waiting must be taken first (its board state
  // is lost: the next sample came).
  void OnRobotState(const robot_state_t& state, int64_t now_us);
  // A board state arrived. Only the newest (by sample_seq) is kept.
  void OnBoardState(const board_state_t& state);

  // The waiting robot state may be ticked at now_us: its board state is here, a newer board state shows its own
  // lost, the wait timed out, or none is expected (the first wait ran out before any board state came).
  bool Ready(int64_t now_us) const;
  // Takes the waiting robot state; *board is the board state to tick it with (nullptr before any).
  const robot_state_t& Take(const board_state_t** board);

  bool waiting() const { return waiting_; }
  int64_t waiting_seq() const { return robot_.sample_seq; }  // of the waiting robot state
  int64_t robot_arrival_us() const { return robot_arrival_us_; }  // wall time the waiting robot state arrived
  int64_t paired() const { return paired_; }      // ticked with the board state of the same sample
  int64_t unpaired() const { return unpaired_; }  // ticked with an older one (lost, late, or none yet)

 private:
  int64_t board_wait_us_;
  robot_state_t robot_{};
  board_state_t board_{};
  bool waiting_ = false, have_board_ = false;
  bool board_expected_ = true;  // until a first wait ran out with no board state at all
  int64_t robot_arrival_us_ = -1;
  int64_t paired_ = 0, unpaired_ = 0;
};

}  // namespace csb::controller
