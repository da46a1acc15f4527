// The report's collation by sample_seq: a sample is released whole and in order whatever order its parts arrive in;
// a part that never comes leaves the sample released after the hold bound with that part null and counted, never
// filled from another sample; resends, late and seq-less messages are counted and dropped.
#include <vector>

#include <gtest/gtest.h>

#include "sample_collator.h"

namespace csb::scenario {
namespace {

// What a released sample held, by the seq each part carried (-1: absent).
struct Released {
  int64_t truth = -1, robot = -1, board = -1, command = -1, debug = -1;
};

class Collation : public ::testing::Test {
 protected:
  SampleCollator collator_{[this](const CollatedSample& s) {
    Released r;
    r.truth = s.truth->sample_seq;
    if (s.robot_estimate) r.robot = s.robot_estimate->sample_seq;
    if (s.board_estimate) r.board = s.board_estimate->sample_seq;
    if (s.command) r.command = s.command->sample_seq;
    if (s.debug) r.debug = s.debug->sample_seq;
    released_.push_back(r);
  }};
  std::vector<Released> released_;

  void Truth(int64_t seq) {
    ground_truth_t t{};
    t.sample_seq = seq;
    t.utime = seq * 500;
    collator_.OnTruth(t);
  }
  void Estimates(int64_t seq) {
    robot_state_t r{};
    r.sample_seq = seq;
    board_state_t b{};
    b.sample_seq = seq;
    collator_.OnBoardEstimate(b);
    collator_.OnRobotEstimate(r);
  }
  void Command(int64_t seq, int8_t mode = motor_command_t::MODE_TORQUE) {
    motor_command_t c{};
    c.sample_seq = seq;
    c.mode = mode;
    collator_.OnCommand(c);
  }
  void Debug(int64_t seq) {
    controller_debug_t d{};
    d.sample_seq = seq;
    collator_.OnDebug(d);
  }
  void Answers(int64_t seq) {
    Estimates(seq);
    Command(seq);
    Debug(seq);
  }
};

TEST_F(Collation, TruthAheadOfItsAnswersIsReleasedWithItsOwnSamplesParts) {
  // Lockstep six samples ahead: truths 0..5 before any answer, then each answer with the truth six later.
  for (int64_t k = 0; k < 6; ++k) Truth(k);
  EXPECT_TRUE(released_.empty());
  for (int64_t k = 0; k < 100; ++k) {
    Truth(k + 6);
    Answers(k);
  }
  ASSERT_EQ(released_.size(), 100u);
  for (int64_t k = 0; k < 100; ++k) {
    const Released& r = released_[static_cast<size_t>(k)];
    EXPECT_EQ(r.truth, k);
    EXPECT_EQ(r.robot, k);
    EXPECT_EQ(r.board, k);
    EXPECT_EQ(r.command, k);
    EXPECT_EQ(r.debug, k);
  }
  const CollationCounts& c = collator_.counts();
  EXPECT_EQ(c.samples, 100);
  EXPECT_EQ(c.without_command + c.without_debug + c.without_robot_estimate + c.without_board_estimate, 0);
}

TEST_F(Collation, PartsBeforeTheirTruthWaitForIt) {
  // Over one socket per channel a sample's answers may be read before its truth.
  Answers(0);
  Command(1);
  Debug(1);
  EXPECT_TRUE(released_.empty());
  Truth(0);
  ASSERT_EQ(released_.size(), 1u);
  Truth(1);
  EXPECT_EQ(released_.size(), 1u);  // sample 1's estimates are still to come
  Estimates(1);
  ASSERT_EQ(released_.size(), 2u);
  EXPECT_EQ(released_[1].robot, 1);
  EXPECT_EQ(released_[1].command, 1);
}

TEST_F(Collation, ALostCommandIsGivenUpOnceTheCommandsHaveGonePastItByTheHold) {
  Truth(0);
  Estimates(0);
  Debug(0);  // the command of sample 0 is lost
  for (int64_t k = 1; k < SampleCollator::kHoldSamples; ++k) {
    Truth(k);
    Answers(k);
  }
  EXPECT_TRUE(released_.empty()) << "released before the commands went the hold past it";
  Truth(SampleCollator::kHoldSamples);
  Answers(SampleCollator::kHoldSamples);
  ASSERT_EQ(released_.size(), static_cast<size_t>(SampleCollator::kHoldSamples + 1));  // 0 .. kHold, in order
  EXPECT_EQ(released_[0].truth, 0);
  EXPECT_EQ(released_[0].command, -1);
  EXPECT_EQ(released_[0].debug, 0);
  EXPECT_EQ(released_[1].command, 1);
  EXPECT_EQ(collator_.counts().without_command, 1);
  // The command coming after all is too late: dropped, counted.
  Command(0);
  EXPECT_EQ(collator_.counts().late_messages, 1);
}

TEST_F(Collation, TruthFarAheadOfItsAnswersWaitsForThem) {
  // A starved reader over one socket per channel: a second of truth read before any answer.
  for (int64_t k = 0; k < 2000; ++k) Truth(k);
  EXPECT_TRUE(released_.empty());
  for (int64_t k = 0; k < 2000; ++k) Answers(k);
  ASSERT_EQ(released_.size(), 2000u);
  EXPECT_EQ(released_[1999].command, 1999);
  EXPECT_EQ(collator_.counts().without_command + collator_.counts().late_messages, 0);
}

TEST_F(Collation, AStackThatNeverAnswersIsReleasedWhenTheRingIsFull) {
  for (int64_t k = 0; k < SampleCollator::kCapacity + 10; ++k) Truth(k);
  ASSERT_EQ(released_.size(), 10u);
  EXPECT_EQ(released_[9].truth, 9);
  EXPECT_EQ(released_[9].command, -1);
  EXPECT_EQ(collator_.counts().without_command, 10);
}

TEST_F(Collation, ADampingAnswerNeedsNoDebug) {
  Truth(0);
  Estimates(0);
  Command(0, motor_command_t::MODE_DAMPING);
  ASSERT_EQ(released_.size(), 1u);
  EXPECT_EQ(released_[0].debug, -1);
  EXPECT_EQ(collator_.counts().damping_answers, 1);
  EXPECT_EQ(collator_.counts().without_debug, 0);
}

TEST_F(Collation, ResendsKeepTheFirstAndSeqLessMessagesAreNotPaired) {
  Truth(0);
  Truth(0);  // resent as the same sample
  Estimates(0);
  Command(-1, motor_command_t::MODE_DAMPING);  // stale-state damping answers no sample
  Command(0);
  Debug(0);
  ASSERT_EQ(released_.size(), 1u);
  EXPECT_EQ(released_[0].command, 0);
  Command(0);  // an answer resent after the release
  const CollationCounts& c = collator_.counts();
  EXPECT_EQ(c.repeated_messages, 1);
  EXPECT_EQ(c.messages_without_sample, 1);
  EXPECT_EQ(c.late_messages, 1);
}

TEST_F(Collation, FlushReleasesWhatIsHeldInOrderAndDropsPartsWithoutTruth) {
  Truth(0);
  Truth(1);
  Answers(1);
  Estimates(2);  // its truth never comes
  Truth(3);
  collator_.Flush();
  ASSERT_EQ(released_.size(), 3u);
  EXPECT_EQ(released_[0].truth, 0);
  EXPECT_EQ(released_[0].robot, -1);
  EXPECT_EQ(released_[1].truth, 1);
  EXPECT_EQ(released_[1].debug, 1);
  EXPECT_EQ(released_[2].truth, 3);
  const CollationCounts& c = collator_.counts();
  EXPECT_EQ(c.samples, 3);
  EXPECT_EQ(c.without_truth, 1);
  EXPECT_EQ(c.without_command, 2);
  EXPECT_EQ(c.without_robot_estimate, 2);
}

TEST_F(Collation, ASeqFarAheadReleasesWhatIsHeldAndStartsThere) {
  Truth(0);
  Truth(1'000'000'000);  // a restarted or corrupted count: no stepping through the gap
  ASSERT_EQ(released_.size(), 1u);
  EXPECT_EQ(released_[0].truth, 0);
  Answers(1'000'000'000);
  ASSERT_EQ(released_.size(), 2u);
  EXPECT_EQ(released_[1].command, 1'000'000'000);
  Truth(5);
  EXPECT_EQ(collator_.counts().late_messages, 1);
}

}  // namespace
}  // namespace csb::scenario
