// Which board state the controller ticks a robot state with: the one of the same sample whatever the arrival
// order, an older one only when its own is lost (a newer message came, or the wait ran out).
#include "csb/controller/sample_pairing.h"

#include <gtest/gtest.h>

namespace csb::controller {
namespace {

robot_state_t Robot(int64_t seq) {
  robot_state_t r{};
  r.sample_seq = seq;
  return r;
}

board_state_t Board(int64_t seq) {
  board_state_t b{};
  b.sample_seq = seq;
  b.theta = 0.01 * static_cast<double>(seq);
  return b;
}

constexpr int64_t kWaitUs = 1000;

TEST(SamplePairing, RobotFirstWaitsForItsBoardState) {
  SamplePairing p(kWaitUs);
  p.OnBoardState(Board(4));
  p.OnRobotState(Robot(5), 100);
  EXPECT_FALSE(p.Ready(100));  // only the previous sample's board state is here
  EXPECT_FALSE(p.Ready(100 + kWaitUs - 1));
  p.OnBoardState(Board(5));
  ASSERT_TRUE(p.Ready(101));
  const board_state_t* board = nullptr;
  EXPECT_EQ(p.Take(&board).sample_seq, 5);
  ASSERT_NE(board, nullptr);
  EXPECT_EQ(board->sample_seq, 5);
  EXPECT_FALSE(p.waiting());
  EXPECT_EQ(p.paired(), 1);
  EXPECT_EQ(p.unpaired(), 0);
}

TEST(SamplePairing, BoardFirstIsReadyAtOnce) {
  SamplePairing p(kWaitUs);
  p.OnBoardState(Board(5));
  p.OnRobotState(Robot(5), 100);
  ASSERT_TRUE(p.Ready(100));
  const board_state_t* board = nullptr;
  p.Take(&board);
  EXPECT_EQ(board->sample_seq, 5);
  EXPECT_EQ(p.paired(), 1);
}

TEST(SamplePairing, ALostBoardStateTimesOutAndTheOlderOneIsUsed) {
  SamplePairing p(kWaitUs);
  p.OnBoardState(Board(4));
  p.OnRobotState(Robot(5), 100);
  EXPECT_FALSE(p.Ready(100 + kWaitUs - 1));
  ASSERT_TRUE(p.Ready(100 + kWaitUs));
  const board_state_t* board = nullptr;
  p.Take(&board);
  EXPECT_EQ(board->sample_seq, 4);
  EXPECT_EQ(p.unpaired(), 1);
  EXPECT_EQ(p.paired(), 0);
}

TEST(SamplePairing, ANewerBoardStateEndsTheWait) {
  SamplePairing p(kWaitUs);
  p.OnBoardState(Board(4));
  p.OnRobotState(Robot(5), 100);
  p.OnBoardState(Board(6));  // 5 overtaken (a delaying proxy) or lost
  EXPECT_TRUE(p.Ready(100));
}

TEST(SamplePairing, AnOlderBoardStateDoesNotReplaceANewerOne) {
  SamplePairing p(kWaitUs);
  p.OnBoardState(Board(5));
  p.OnBoardState(Board(3));
  p.OnRobotState(Robot(5), 100);
  const board_state_t* board = nullptr;
  ASSERT_TRUE(p.Ready(100));
  p.Take(&board);
  EXPECT_EQ(board->sample_seq, 5);
}

// The first sample waits for its board state like any other (the first tick must not depend on the order
// either); a robot without a board (no board state within the first wait) is not waited for again.
TEST(SamplePairing, NoBoardStateAtAllIsWaitedForOnce) {
  SamplePairing p(kWaitUs);
  p.OnRobotState(Robot(1), 100);
  EXPECT_FALSE(p.Ready(100));
  ASSERT_TRUE(p.Ready(100 + kWaitUs));
  const board_state_t* board = reinterpret_cast<const board_state_t*>(&p);
  p.Take(&board);
  EXPECT_EQ(board, nullptr);
  p.OnRobotState(Robot(2), 200);
  EXPECT_TRUE(p.Ready(200));
  p.Take(&board);
  p.OnBoardState(Board(3));  // a board after all: waited for from now on
  p.OnRobotState(Robot(4), 300);
  EXPECT_FALSE(p.Ready(300));
}

}  // namespace
}  // namespace csb::controller
