// Operator commands held until the message time they carry (HeldOperatorCommands): taken at the first tick at or
// after it, in the order they came; a command stamped absurdly far ahead is handed over at once (to be refused);
// a full store drops the oldest.
#include "csb/controller/held_operator_commands.h"

#include <vector>

#include <gtest/gtest.h>

namespace csb::controller {
namespace {

operator_command_t At(int64_t utime, int8_t mode = operator_command_t::MODE_RIDE) {
  operator_command_t c{};
  c.utime = utime;
  c.mode = mode;
  return c;
}

std::vector<int64_t> TakeDue(HeldOperatorCommands* held, int64_t utime, double horizon_us = 5e5) {
  std::vector<int64_t> taken;
  held->TakeDue(utime, horizon_us, [&taken](const operator_command_t& c) { taken.push_back(c.utime); });
  return taken;
}

TEST(HeldOperatorCommands, ACommandIsTakenAtTheFirstTickAtOrAfterItsTime) {
  HeldOperatorCommands held;
  ASSERT_TRUE(held.Hold(At(50'000)));
  ASSERT_TRUE(held.Hold(At(20'000)));
  EXPECT_TRUE(TakeDue(&held, 19'500).empty());
  EXPECT_EQ(TakeDue(&held, 20'000), (std::vector<int64_t>{20'000}));
  EXPECT_TRUE(TakeDue(&held, 49'500).empty());
  EXPECT_EQ(TakeDue(&held, 50'500), (std::vector<int64_t>{50'000}));  // one tick late: at the next one
  EXPECT_EQ(held.size(), 0);
}

TEST(HeldOperatorCommands, DueCommandsComeInTheOrderTheyArrived) {
  HeldOperatorCommands held;
  held.Hold(At(30'000));
  held.Hold(At(10'000));  // older, came later: the operator gate refuses it as out of order
  held.Hold(At(20'000));
  EXPECT_EQ(TakeDue(&held, 40'000), (std::vector<int64_t>{30'000, 10'000, 20'000}));
}

TEST(HeldOperatorCommands, OneStampedBeyondTheHorizonIsHandedOverAtOnce) {
  HeldOperatorCommands held;
  held.Hold(At(100'000'000));  // 100 s ahead of a 0.5 s timeout
  held.Hold(At(300'000));
  EXPECT_EQ(TakeDue(&held, 0), (std::vector<int64_t>{100'000'000}));
  EXPECT_EQ(held.size(), 1);
}

TEST(HeldOperatorCommands, AFullStoreDropsTheOldestForTheNewest) {
  HeldOperatorCommands held;
  for (int i = 0; i < HeldOperatorCommands::kCapacity; ++i) EXPECT_TRUE(held.Hold(At(1000 + i)));
  EXPECT_FALSE(held.Hold(At(5000, operator_command_t::MODE_DAMPING)));
  const std::vector<int64_t> taken = TakeDue(&held, 10'000);
  ASSERT_EQ(taken.size(), static_cast<size_t>(HeldOperatorCommands::kCapacity));
  EXPECT_EQ(taken.front(), 1001);  // 1000 gave way
  EXPECT_EQ(taken.back(), 5000);   // the newest, a damping, is kept
}

}  // namespace
}  // namespace csb::controller
