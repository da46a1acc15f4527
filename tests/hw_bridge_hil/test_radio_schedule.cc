#include "csb/robot_emulator/radio_schedule.h"

#include <gtest/gtest.h>

namespace csb::robot_emulator {
namespace {

TEST(RadioSchedule, ChangesApplyAtTheirTimeAfterTheRelease) {
  std::string error;
  auto ride = ParseRadioChanges("0:6=1,0=0.5", &error);
  auto stand = ParseRadioChanges("30:6=0", &error);
  auto lost = ParseRadioChanges("31.5:signal=0", &error);
  ASSERT_TRUE(ride && stand && lost) << error;
  std::vector<RadioChange> all = *stand;
  all.insert(all.end(), lost->begin(), lost->end());
  all.insert(all.end(), ride->begin(), ride->end());  // out of order: sorted by the schedule
  RadioSchedule schedule(DefaultRadio(), all);

  EXPECT_EQ(schedule.At(-1.0).channel[6], 0.0f) << "on the gantry the transmitter is at rest";
  EXPECT_EQ(schedule.At(-1.0).channel[8], 1.0f) << "safe-torque-off released by default";
  const RadioState& riding = schedule.At(0.0);
  EXPECT_EQ(riding.channel[6], 1.0f);
  EXPECT_EQ(riding.channel[0], 0.5f);
  EXPECT_EQ(schedule.At(29.999).channel[6], 1.0f);
  EXPECT_EQ(schedule.At(30.0).channel[6], 0.0f);
  EXPECT_EQ(schedule.At(30.0).channel[0], 0.5f) << "untouched channels keep their value";
  EXPECT_TRUE(schedule.At(31.0).signal_good);
  EXPECT_FALSE(schedule.At(31.5).signal_good);
}

TEST(RadioSchedule, MalformedChangesAreRefusedWithTheReason) {
  std::string error;
  EXPECT_FALSE(ParseRadioChanges("6=1", &error));
  EXPECT_NE(error.find("T:CH=V"), std::string::npos) << error;
  EXPECT_FALSE(ParseRadioChanges("-1:6=1", &error));
  EXPECT_FALSE(ParseRadioChanges("0:16=1", &error));
  EXPECT_NE(error.find("0..15"), std::string::npos) << error;
  EXPECT_FALSE(ParseRadioChanges("0:6=2", &error));
  EXPECT_NE(error.find("[-1, 1]"), std::string::npos) << error;
  EXPECT_FALSE(ParseRadioChanges("0:6=nan", &error));
  EXPECT_FALSE(ParseRadioChanges("0:", &error));
  EXPECT_FALSE(ParseRadioChanges("0:x=1", &error));
}

}  // namespace
}  // namespace csb::robot_emulator
