#include <gtest/gtest.h>

#include <csb/sample_clock.h>

namespace csb {
namespace {

TEST(SampleClock, HasNoTimeBeforeTheFirstSampleAndMovesOnFromTheNewest) {
  SampleClock clock;
  EXPECT_FALSE(clock.Now(123456789).has_value()) << "no sample: no clock to stamp a command with";
  EXPECT_FALSE(clock.arrival_us().has_value());
  clock.OnSample(0, 5000000);  // the first lockstep sample is at simulated time 0
  ASSERT_TRUE(clock.Now(5000000).has_value());
  EXPECT_EQ(*clock.Now(5000000), 0);
  EXPECT_EQ(*clock.Now(5020000), 20000);
  clock.OnSample(40000, 5030000);
  EXPECT_EQ(*clock.Now(5035000), 45000);
  EXPECT_EQ(*clock.Now(5029000), 40000) << "never behind the newest sample";
  EXPECT_EQ(*clock.arrival_us(), 5030000);
}

}  // namespace
}  // namespace csb
