// Pairs each robot state with the board state of the same sample (sample_seq), so that a tick never depends on
// which of the two messages the transport delivered first. The estimator publishes both for every robot sample;
// over one multicast socket they arrive in publishing order, over one socket per channel (mpudpm) in any order,
// with several samples in flight at once (a lockstep simulator runs ahead of its answers), and a fault proxy may
// lose either. Robot states are ticked in the order they came, each once its board state is here, a newer board
// state shows it lost (the board channel keeps its order), or `board_wait_us` of wall time passed after a drain of
// everything delivered (the robot must not stall on a board state that never comes); it is then ticked with the
// newest older board state and counted as unpaired. Only a board state that never comes ends a wait by the clock,
// so lockstep results do not depend on the machine's speed. Fixed storage, nothing allocated.
#pragma once

#include <array>
#include <cstdint>

#include <csb/board_state_t.hpp>
#include <csb/fixed_queue.h>
#include <csb/robot_state_t.hpp>

namespace csb::controller {

class SamplePairing {
 public:
  static constexpr int kCapacity = 16;

  explicit SamplePairing(int64_t board_wait_us) : board_wait_us_(board_wait_us) {}

  // A robot state arrived at wall time now_us: queued behind those waiting. False when the queue is full: the
  // oldest must be taken first (Ready() says so).
  bool OnRobotState(const robot_state_t& state, int64_t now_us);
  // A board state arrived: kept by its sample.
  void OnBoardState(const board_state_t& state);

  // The oldest waiting robot state may be ticked at now_us: its board state is here, a newer board state shows its
  // own lost, the queue is full, none is expected (the first wait ran out before any board state came), or, when
  // clock_may_end_wait (the caller has handled everything delivered), the wait timed out.
  bool Ready(int64_t now_us, bool clock_may_end_wait = true) const;
  // Takes the oldest waiting robot state; *board is the board state to tick it with (nullptr before any).
  const robot_state_t& Take(const board_state_t** board);

  bool waiting() const { return !robots_.empty(); }
  bool Queued(int64_t seq) const;  // a robot state of that sample waits
  int64_t robot_arrival_us() const { return taken_arrival_us_; }        // wall time the last taken one arrived
  int64_t paired() const { return paired_; }      // ticked with the board state of the same sample
  int64_t unpaired() const { return unpaired_; }  // ticked with an older one (lost, late, or none yet)

 private:
  struct Waiting {
    robot_state_t state{};
    int64_t arrival_us = 0;
  };
  const board_state_t* BoardOf(int64_t seq) const;
  const board_state_t* NewestBefore(int64_t seq) const;

  int64_t board_wait_us_ = 0;
  FixedQueue<Waiting, kCapacity> robots_;
  std::array<board_state_t, kCapacity> boards_{};  // by sample_seq modulo kCapacity
  std::array<bool, kCapacity> have_board_{};
  board_state_t newest_board_{};
  bool have_newest_ = false;
  bool board_expected_ = true;  // until a first wait ran out with no board state at all
  robot_state_t taken_{};
  int64_t taken_arrival_us_ = -1;
  int64_t paired_ = 0, unpaired_ = 0;
};

}  // namespace csb::controller
