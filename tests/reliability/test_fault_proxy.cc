// The fault proxy's parts: the loss and delay decisions, the IMU faults, and the relay over LCM (in a private
// network namespace).

#include <cmath>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/checked_subscription.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/monotonic_clock.h>
#include <csb/robot_state_t.hpp>

#include "fault_plan.h"
#include "fault_proxy.h"
#include "imu_faults.h"
#include "lockstep_answers.h"

namespace csb::fault_proxy {
namespace {

TEST(LossAndDelay, LosesTheGivenFractionAtRandom) {
  FaultPlan plan;
  plan.drop_fraction = 0.1;
  LossAndDelay loss(plan);
  int lost = 0, run = 0, longest_run = 0;
  constexpr int kMessages = 100000;
  for (int k = 0; k < kMessages; ++k) {
    const bool is_lost = loss.Decide(k * 500).fate == Fate::kRandomLoss;
    lost += is_lost;
    run = is_lost ? run + 1 : 0;
    longest_run = std::max(longest_run, run);
  }
  EXPECT_NEAR(lost / static_cast<double>(kMessages), 0.1, 0.005);
  EXPECT_LE(longest_run, 8);  // independent losses: a run of 9 has probability 1e-9 per message
}

TEST(LossAndDelay, TheBlackoutWindowIsInMessageTime) {
  FaultPlan plan;
  plan.blackout_start_s = 5.0;
  plan.blackout_duration_s = 0.02;
  LossAndDelay loss(plan);
  int blacked_out = 0;
  for (int64_t utime = 4'000'000; utime < 6'000'000; utime += 500) {
    const bool out = loss.Decide(utime).fate == Fate::kBlackout;
    blacked_out += out;
    EXPECT_EQ(out, utime >= 5'000'000 && utime < 5'020'000) << utime;
  }
  EXPECT_EQ(blacked_out, 40);
}

TEST(LossAndDelay, DelayIsTheGivenLatencyPlusJitter) {
  FaultPlan plan;
  plan.delay_ms = 2.0;
  plan.jitter_ms = 1.0;
  LossAndDelay loss(plan);
  int64_t lo = 1 << 30, hi = 0;
  for (int k = 0; k < 10000; ++k) {
    const int64_t d = loss.Decide(k).delay_us;
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  EXPECT_GE(lo, 2000);
  EXPECT_LT(lo, 2010);
  EXPECT_LE(hi, 3000);
  EXPECT_GT(hi, 2990);
}

robot_output_t Sample(int64_t utime) {
  robot_output_t s{};
  s.utime = utime;
  s.imu_data_good = true;
  s.imu_orientation[0] = 1.0;
  s.imu_angular_velocity[2] = 1e-6 * utime;
  s.imu_linear_acceleration[2] = 9.81 + 1e-7 * utime;
  return s;
}

TEST(ImuFaults, FrozenReadingsRepeatTheLastOneBeforeTheFreezeAndTheRestIsUntouched) {
  FaultPlan plan;
  plan.freeze_imu_at_s = 1.0;
  plan.freeze_imu_duration_s = 0.5;
  ImuFaults faults(plan);
  robot_output_t s = Sample(999'500);
  EXPECT_FALSE(faults.Apply(&s));
  const double held_gyro = s.imu_angular_velocity[2];
  for (int64_t utime = 1'000'000; utime < 1'500'000; utime += 500) {
    s = Sample(utime);
    s.motor_position[0] = 0.25;
    ASSERT_TRUE(faults.Apply(&s));
    EXPECT_EQ(s.imu_angular_velocity[2], held_gyro);
    EXPECT_EQ(s.motor_position[0], 0.25);
  }
  s = Sample(1'500'000);
  EXPECT_FALSE(faults.Apply(&s));
  EXPECT_EQ(s.imu_angular_velocity[2], 1.5);
}

TEST(ImuFaults, GyroBiasIsAdded) {
  FaultPlan plan;
  plan.gyro_bias = {0.01, -0.02, 0.03};
  ImuFaults faults(plan);
  robot_output_t s = Sample(0);
  faults.Apply(&s);
  EXPECT_DOUBLE_EQ(s.imu_angular_velocity[0], 0.01);
  EXPECT_DOUBLE_EQ(s.imu_angular_velocity[1], -0.02);
  EXPECT_DOUBLE_EQ(s.imu_angular_velocity[2], 0.03);
}

TEST(HeldCommand, TheLastCommandIsHeldFor10msThenTheTorquesAreZero) {
  motor_command_t last{};
  last.utime = 1'000'000;
  last.sample_seq = 2000;
  last.command_seq = 77;
  last.mode = motor_command_t::MODE_TORQUE;
  for (int k = 0; k < 10; ++k) last.torque[k] = 10.0 + k;
  const motor_command_t held = HeldCommand(last, 1'000'000, 1'009'500, 2019);
  EXPECT_EQ(held.mode, int8_t{motor_command_t::MODE_TORQUE});
  EXPECT_EQ(held.sample_seq, 2019);
  EXPECT_EQ(held.utime, 1'000'000);  // the time of the state behind it: 9.5 ms old
  EXPECT_EQ(held.torque[9], 19.0);
  EXPECT_LT(held.command_seq, 0);  // told apart from the controller's own
  // The timeout counts from the command's arrival, not from its state's time.
  EXPECT_EQ(HeldCommand(last, 1'003'000, 1'012'500, 2025).mode, int8_t{motor_command_t::MODE_TORQUE});
  const motor_command_t zeroed = HeldCommand(last, 1'000'000, 1'010'000, 2020);
  EXPECT_EQ(zeroed.mode, int8_t{motor_command_t::MODE_ZERO});
  for (double t : zeroed.torque) EXPECT_EQ(t, 0.0);
}

motor_command_t ControllerCommand(int64_t state_seq, double torque) {
  motor_command_t c{};
  c.utime = state_seq * 500;
  c.sample_seq = state_seq;
  c.command_seq = state_seq;
  c.mode = motor_command_t::MODE_TORQUE;
  for (double& t : c.torque) t = torque;
  return c;
}

// A 3 ms delay in lockstep: sample 10 is answered with the controller's answer to state 4, the one released to it
// at that sample, relabelled for sample 10; nothing else is taken for it.
TEST(LockstepAnswers, EachSampleIsAnsweredWithTheAnswerToTheNewestReleasedState) {
  LockstepAnswers answers;
  // Before any state reached the controller, the robot has no input: zero torque, for that sample.
  const std::optional<motor_command_t> first = answers.OnSample(0, 0, -1);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->mode, int8_t{motor_command_t::MODE_ZERO});
  EXPECT_EQ(first->sample_seq, 0);
  EXPECT_LT(first->command_seq, 0);

  EXPECT_FALSE(answers.OnSample(10, 5000, 4).has_value());  // state 4 released: its answer is awaited
  EXPECT_TRUE(answers.awaiting());
  EXPECT_FALSE(answers.OnCommand(ControllerCommand(3, 1.0)).has_value());  // released with it, older
  const std::optional<motor_command_t> a = answers.OnCommand(ControllerCommand(4, 2.0));
  ASSERT_TRUE(a.has_value());
  EXPECT_FALSE(answers.awaiting());
  EXPECT_EQ(a->sample_seq, 10);
  EXPECT_EQ(a->utime, 2000);  // state 4's time: the simulator sees the state behind it 3 ms old
  EXPECT_EQ(a->mode, int8_t{motor_command_t::MODE_TORQUE});
  EXPECT_EQ(a->torque[0], 2.0);
  EXPECT_LT(a->command_seq, 0);
  // Its own answer, and a repeat of an answered sample (damping while stale), are not answers.
  EXPECT_FALSE(answers.OnCommand(*a).has_value());
  EXPECT_FALSE(answers.OnCommand(ControllerCommand(4, 9.0)).has_value());
}

// A gap in the jitter: no newer state reached the controller, so the robot holds its last input, and 10 ms after
// it zeroes the torques, as it does for a missing command.
TEST(LockstepAnswers, WithoutANewerStateTheLastAnswerIsHeldThenZeroed) {
  LockstepAnswers answers;
  EXPECT_FALSE(answers.OnSample(10, 5000, 4).has_value());
  ASSERT_TRUE(answers.OnCommand(ControllerCommand(4, 2.0)).has_value());
  const std::optional<motor_command_t> held = answers.OnSample(11, 5500, -1);
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->sample_seq, 11);
  EXPECT_EQ(held->mode, int8_t{motor_command_t::MODE_TORQUE});
  EXPECT_EQ(held->torque[5], 2.0);
  // A state older than the newest handed on is dropped by the controller: not awaited either.
  const std::optional<motor_command_t> still = answers.OnSample(29, 14500, -1);
  ASSERT_TRUE(still.has_value());
  EXPECT_EQ(still->mode, int8_t{motor_command_t::MODE_TORQUE});  // 9.5 ms after the last answer
  const std::optional<motor_command_t> zeroed = answers.OnSample(30, 15000, -1);
  ASSERT_TRUE(zeroed.has_value());
  EXPECT_EQ(zeroed->mode, int8_t{motor_command_t::MODE_ZERO});
  for (double t : zeroed->torque) EXPECT_EQ(t, 0.0);
}

// A message lost on the way (on a loaded machine, loopback multicast drops some): the simulator resends the
// sample, and gets the answer again, or the held command if the controller's answer never came.
TEST(LockstepAnswers, AResentSampleIsAnsweredAgainOrWithTheHeldCommand) {
  LockstepAnswers answers;
  EXPECT_FALSE(answers.OnSample(10, 5000, 4).has_value());
  ASSERT_TRUE(answers.OnCommand(ControllerCommand(4, 2.0)).has_value());
  const std::optional<motor_command_t> again = answers.OnResend(10);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->sample_seq, 10);
  EXPECT_EQ(again->torque[0], 2.0);
  EXPECT_FALSE(answers.OnSample(11, 5500, 5).has_value());  // the controller's answer to state 5 is lost
  const std::optional<motor_command_t> held = answers.OnResend(11);
  ASSERT_TRUE(held.has_value());
  EXPECT_FALSE(answers.awaiting());
  EXPECT_EQ(held->sample_seq, 11);
  EXPECT_EQ(held->utime, 2000);  // the held answer to state 4, 4.5 ms old by now
  EXPECT_EQ(held->torque[0], 2.0);
  EXPECT_FALSE(answers.OnResend(3).has_value());  // a sample it never saw
}

TEST(MessageUtime, ReadsTheFirstFieldOfAnyStackMessage) {
  robot_state_t m{};
  m.utime = 123456789012;
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  EXPECT_EQ(MessageUtime(buf.data(), static_cast<int>(buf.size())), 123456789012);
  EXPECT_EQ(MessageUtime(buf.data(), 15), -1);
}

// Over LCM: every state message comes out under the prefix, but the lost ones, and untouched.
TEST(FaultProxy, RelaysUnderThePrefixAndLosesTheGivenFraction) {
  csb::Lcm proxy_lcm(channel::kDefaultLcmUrl), peer(channel::kDefaultLcmUrl);
  ASSERT_TRUE(proxy_lcm.good() && peer.good());
  ProxyOptions o;
  o.relayed_channels = {channel::kRobotState};
  o.faulty_channels = {channel::kRobotState};
  o.plan.drop_fraction = 0.1;
  FaultProxy proxy(&proxy_lcm, o);
  volatile std::sig_atomic_t stop = 0;
  std::thread loop([&] { proxy.Run(&stop); });
  int received = 0;
  bool intact = true;
  CheckedSubscription<robot_state_t> sub(&peer, "FAULT_CASSIE_STATE", [&](const robot_state_t& s) {
    ++received;
    intact = intact && s.pelvis_position[2] == 1e-6 * s.utime;
  });
  constexpr int kSent = 2000;
  for (int k = 0; k < kSent; ++k) {
    robot_state_t s{};
    s.utime = k * 500;
    s.pelvis_position[2] = 1e-6 * s.utime;
    const int before = received;
    peer.publish(channel::kRobotState, &s);
    // Paced by the proxy: the next state goes out once this one is relayed (or, lost by the proxy, after 5 ms),
    // so that a loaded machine that stalls the proxy's thread cannot overflow a socket's buffer: the losses
    // counted are the proxy's own.
    const int64_t give_up = MonotonicMicros() + 5000;
    while (received == before && MonotonicMicros() < give_up) HandleAvailable(&peer, 1);
  }
  for (int i = 0; i < 50; ++i) HandleAvailable(&peer, 10);
  stop = 1;
  loop.join();
  EXPECT_TRUE(intact);
  EXPECT_EQ(proxy.counters().received, kSent);
  EXPECT_EQ(received, kSent - proxy.counters().lost_random);
  EXPECT_NEAR(proxy.counters().lost_random / static_cast<double>(kSent), 0.1, 0.03);
}

}  // namespace
}  // namespace csb::fault_proxy
