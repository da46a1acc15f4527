// BridgeCycle, the bridge's work between its sockets: which command goes out at once, what the datagram carries,
// and how a bad robot datagram is kept out of the stack and out of the loss accounting.
#include "csb/hw_bridge/bridge_cycle.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "robot_peer.h"

namespace csb::hw_bridge {
namespace {

class BridgeCycleTest : public ::testing::Test {
 protected:
  // The robot's datagram number `seq` (its header's first byte) with the typical standing readings.
  bool Sample(uint8_t seq, int64_t now, bool finite = true) {
    CassieOut state = testing::TypicalState();
    if (!finite) state.right_leg.drives[3].position = std::nanf("");
    std::array<uint8_t, kRobotDatagramSize> d{};
    d[0] = seq;
    PackCassieOut(state, d.data() + kHeaderSize);
    return cycle_.OnRobotDatagram(d.data(), now);
  }
  bool Command(int64_t sample_seq, double torque, int64_t now) {
    csb::motor_command_t c{};
    c.utime = now;
    c.sample_seq = sample_seq;
    c.mode = csb::motor_command_t::MODE_TORQUE;
    for (double& t : c.torque) t = torque;
    return cycle_.OnCommand(c, now);
  }
  CassieUserIn Datagram(int64_t now) {
    std::array<uint8_t, kCommandDatagramSize> d{};
    cycle_.WriteCommandDatagram(now, d.data());
    last_header_ = {d[0], d[1]};
    CassieUserIn in;
    UnpackCassieUserIn(d.data() + kHeaderSize, &in);
    return in;
  }

  BridgeCycle cycle_{SupervisorConfig{}};
  std::array<uint8_t, 2> last_header_{};
};

TEST_F(BridgeCycleTest, OnlyTheFirstCommandForTheNewestSampleGoesOutAtOnce) {
  ASSERT_TRUE(Sample(1, 1000));
  EXPECT_EQ(cycle_.latest_sample_seq(), 0);
  EXPECT_EQ(cycle_.robot_output().seq, 0);
  EXPECT_EQ(cycle_.robot_output().utime, 1000);
  EXPECT_TRUE(Command(0, 5.0, 1100));
  EXPECT_FALSE(Command(0, 6.0, 1150)) << "the sample was answered already";
  ASSERT_TRUE(Sample(2, 1500));
  EXPECT_FALSE(Command(0, 7.0, 1600)) << "a command for an older sample is not sent at once";
  // ...but the supervisor holds it: the deadline's send carries it.
  const CassieUserIn held = Datagram(1650);
  for (int m = 0; m < kNumMotors; ++m) EXPECT_NEAR(held.torque[m], 7.0, 1e-6) << "motor " << m;
  EXPECT_TRUE(Command(1, 8.0, 1700));
  EXPECT_EQ(cycle_.supervisor_mode(), SupervisorMode::kCommand);
}

TEST_F(BridgeCycleTest, TheDatagramCarriesTheSupervisorsOutputAndTheRobotsNumberBack) {
  ASSERT_TRUE(Sample(41, 1000));
  ASSERT_TRUE(Command(0, 450.0, 1100));  // over every joint's limit, under the 500 N m out-of-range bound
  const CassieUserIn out = Datagram(1100);
  const auto limit = SupervisorConfig{}.torque_limit.PerMotor();
  for (int m = 0; m < kNumMotors; ++m) EXPECT_NEAR(out.torque[m], limit[m], 1e-3) << "motor " << m;
  EXPECT_EQ(last_header_[1], 41) << "the robot's number echoed";
}

TEST_F(BridgeCycleTest, ANonFiniteDatagramIsAnAccountedSampleThatIsNotPublished) {
  ASSERT_TRUE(Sample(1, 1000));
  EXPECT_FALSE(Sample(2, 1500, /*finite=*/false)) << "not to be published";
  EXPECT_EQ(cycle_.latest_sample_seq(), 1) << "but it was the robot's sample: the estimator sees seq 1 missing";
  EXPECT_EQ(cycle_.header().stats().received, 2u);
  ASSERT_TRUE(Sample(3, 2000));
  EXPECT_EQ(cycle_.latest_sample_seq(), 2);
  EXPECT_EQ(cycle_.header().stats().lost, 0u) << "its header counted: no loss shows";
  EXPECT_EQ(cycle_.robot_output().seq, 2);
}

TEST_F(BridgeCycleTest, OneDatagramPerSampleACommandAfterTheDeadlinesSendIsHeldForTheNext) {
  ASSERT_TRUE(Sample(1, 1000));
  EXPECT_FALSE(cycle_.sample_answered());
  cycle_.MarkSampleAnswered();  // the deadline's datagram went with the held output
  EXPECT_FALSE(Command(0, 5.0, 1400)) << "its sample already had its datagram";
  const CassieUserIn next = Datagram(1550);  // what the next sample's datagram carries
  for (int m = 0; m < kNumMotors; ++m) EXPECT_NEAR(next.torque[m], 5.0, 1e-6) << "motor " << m;
  ASSERT_TRUE(Sample(2, 1500));
  EXPECT_TRUE(Command(1, 6.0, 1600)) << "a new sample, answered in time, goes at once";
}

TEST_F(BridgeCycleTest, EncodedMessagesDecodeBackToTheSample) {
  ASSERT_TRUE(Sample(1, 1000));
  const EncodedMessage encoded = cycle_.EncodeRobotOutput();
  ASSERT_GT(encoded.size, 0);
  csb::robot_output_t back{};
  ASSERT_EQ(back.decode(encoded.data, 0, encoded.size), encoded.size);
  for (int m = 0; m < kNumMotors; ++m) {
    EXPECT_EQ(back.motor_velocity[m], cycle_.robot_output().motor_velocity[m]);
    EXPECT_NEAR(back.motor_velocity[m], testing::TypicalVelocity(m), 1e-6);
  }
}

}  // namespace
}  // namespace csb::hw_bridge
