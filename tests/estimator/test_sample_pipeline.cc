// SamplePipeline's pairing of a simulator's board sample with the robot sample of the same seq (board_every): the
// estimates must not depend on which of the two messages came first (over one socket per channel either may), a
// lost board sample must not stall the estimator, and a resent robot sample waits for the board sample behind it.
#include "csb/estimator/sample_pipeline.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <csb/cassie_joints.h>
#include <csb/cassie_model/cassie_model.h>

#include "board_motion.h"
#include "csb/estimator/cassie_leg_kinematics.h"

namespace csb::estimator {
namespace {

constexpr int64_t kTickUs = 500;
constexpr int kBoardEvery = 2;

template <typename Message>
std::vector<uint8_t> Encoded(const Message& m) {
  std::vector<uint8_t> bytes(m.getEncodedSize());
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// Cassie standing on a board that rolls and turns (the board estimate changes with every board sample), a little
// noise on the readings.
std::vector<uint8_t> RobotOutput(int64_t k, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 1e-3);
  const double motor[kNumMotors] = {0.0045, 0, 0.4973, -1.1997, -1.5968, -0.0045, 0, 0.4973, -1.1997, -1.5968};
  robot_output_t m{};
  m.utime = k * kTickUs;
  m.seq = k;
  for (int i = 0; i < kNumMotors; ++i) m.motor_position[i] = motor[i] + noise(*rng);
  m.joint_position[kLeftShinEncoder] = m.joint_position[kRightShinEncoder] = -0.03;
  m.joint_position[kLeftTarsusEncoder] = m.joint_position[kRightTarsusEncoder] = 1.4267;
  m.imu_data_good = true;
  m.imu_orientation[0] = 1.0;
  for (int i = 0; i < 3; ++i) m.imu_linear_acceleration[i] = (i == 2 ? 9.81 : 0.0) + noise(*rng);
  m.radio_channel[8] = 1.0;
  m.is_calibrated = true;
  return Encoded(m);
}

std::vector<uint8_t> BoardSensors(int64_t k) {
  const test_support::SteadyBoardMotion motion{test_support::TestBoardGeometry(), 0.5, -0.2, 0.3, 0.0, 0.0, M_PI / 2};
  const BoardSample s = motion.Sample(static_cast<double>(k * kTickUs) * 1e-6, k);
  board_sensors_t m{};
  m.utime = s.utime;
  m.seq = k;  // as sim_bridge: the seq of the robot sample it was taken with
  m.pad_angle_back = s.pad_angle_back;
  m.pad_angle_front = s.pad_angle_front;
  // Noisy readings: a steady motion without noise would be predicted exactly from the previous board sample.
  std::mt19937 rng(static_cast<unsigned>(k));
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < 4; ++i) m.wheel_speed[i] = s.wheel_speed[i] + noise(rng);
  for (int i = 0; i < 3; ++i) m.gyro[i] = s.gyro[i] + 0.01 * noise(rng);
  m.accel[2] = 9.81;
  return Encoded(m);
}

class SamplePipelinePairing : public ::testing::Test {
 protected:
  SamplePipelinePairing()
      : config_(LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH)),
        model_(cassie_model::CassieModel::FromUrdfFile(cassie_model::DefaultReducedUrdfPath())),
        legs_(model_) {}

  // The published estimates (board state bytes then robot state bytes) of samples 0..n-1, each board sample sent
  // before its robot sample or after it.
  std::vector<std::vector<uint8_t>> Estimates(int n, bool board_first, SamplePipeline* p) {
    std::mt19937 rng(5);
    std::vector<std::vector<uint8_t>> out;
    auto keep = [&](bool ready) {
      for (; ready; ready = p->NextEstimate(0.0)) {
        out.push_back(Encoded(p->board_out()));
        out.push_back(Encoded(p->robot_out()));
      }
    };
    for (int64_t k = 0; k < n; ++k) {
      const std::vector<uint8_t> robot = RobotOutput(k, &rng);
      const bool board_sample = k % kBoardEvery == 0;
      const std::vector<uint8_t> board = BoardSensors(k);
      const double t = 1e-6 * static_cast<double>(k * kTickUs);
      if (board_sample && board_first) keep(p->OnBoardBytes(board.data(), static_cast<int>(board.size()), t));
      keep(p->OnRobotBytes(robot.data(), static_cast<int>(robot.size()), t));
      if (board_sample && !board_first) keep(p->OnBoardBytes(board.data(), static_cast<int>(board.size()), t));
    }
    return out;
  }

  const EstimatorConfig config_;
  const cassie_model::CassieModel model_;
  const CassieLegKinematics legs_;
};

TEST_F(SamplePipelinePairing, EstimatesDoNotDependOnWhetherTheBoardSampleCameFirst) {
  constexpr int kSamples = 200;
  SamplePipeline board_first(config_, legs_, kBoardEvery), robot_first(config_, legs_, kBoardEvery);
  const auto a = Estimates(kSamples, true, &board_first);
  const auto b = Estimates(kSamples, false, &robot_first);
  ASSERT_EQ(a.size(), 2u * kSamples);  // one board and one robot state per robot sample
  ASSERT_EQ(b.size(), a.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "estimate message " << i;
  EXPECT_EQ(robot_first.estimator().counters().robot_samples, kSamples);  // every sample estimated, none refused
  EXPECT_EQ(robot_first.estimator().counters().board_samples, kSamples / kBoardEvery);
  EXPECT_EQ(robot_first.waited_for_board(), kSamples / kBoardEvery);
  EXPECT_EQ(robot_first.without_their_board_sample(), 0);
  // Without the pairing (the robot's own board clock), the robot-first order estimates each board instant with
  // the previous board sample: the estimates differ, which is what the pairing is for.
  SamplePipeline unpaired(config_, legs_, 0);
  const auto c = Estimates(kSamples, false, &unpaired);
  ASSERT_EQ(c.size(), a.size());
  int differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += a[i] != c[i] ? 1 : 0;
  EXPECT_GT(differing, kSamples / 2);
}

TEST_F(SamplePipelinePairing, ALostBoardSampleDoesNotStallAndAResentRobotSampleWaitsForItsOwn) {
  SamplePipeline p(config_, legs_, kBoardEvery);
  std::mt19937 rng(5);
  const std::vector<uint8_t> robot0 = RobotOutput(0, &rng), board0 = BoardSensors(0);
  EXPECT_FALSE(p.OnRobotBytes(robot0.data(), static_cast<int>(robot0.size()), 0.0));  // waits for board 0
  EXPECT_FALSE(p.OnRobotBytes(robot0.data(), static_cast<int>(robot0.size()), 0.2));  // resent: still waits
  EXPECT_TRUE(p.OnBoardBytes(board0.data(), static_cast<int>(board0.size()), 0.2));   // its board: estimated
  EXPECT_EQ(p.robot_out().sample_seq, 0);
  EXPECT_EQ(p.without_their_board_sample(), 0);
  const std::vector<uint8_t> robot1 = RobotOutput(1, &rng), robot2 = RobotOutput(2, &rng),
                             robot3 = RobotOutput(3, &rng), board4 = BoardSensors(4);
  EXPECT_TRUE(p.OnRobotBytes(robot1.data(), static_cast<int>(robot1.size()), 0.3));   // no board instant
  EXPECT_FALSE(p.OnRobotBytes(robot2.data(), static_cast<int>(robot2.size()), 0.3));  // board 2 never comes
  EXPECT_FALSE(p.OnRobotBytes(robot3.data(), static_cast<int>(robot3.size()), 0.3));  // in order: behind 2
  // Board 4 shows board 2 lost: 2 is estimated without it, then 3, in order; board 4 waits for robot sample 4.
  EXPECT_TRUE(p.OnBoardBytes(board4.data(), static_cast<int>(board4.size()), 0.3));
  EXPECT_EQ(p.robot_out().sample_seq, 2);
  EXPECT_TRUE(p.NextEstimate(0.3));
  EXPECT_EQ(p.robot_out().sample_seq, 3);
  EXPECT_FALSE(p.NextEstimate(0.3));
  EXPECT_EQ(p.without_their_board_sample(), 1);
  EXPECT_EQ(p.estimator().counters().robot_samples, 4);
  EXPECT_EQ(p.estimator().counters().board_samples, 1);
  const std::vector<uint8_t> robot4 = RobotOutput(4, &rng);
  EXPECT_TRUE(p.OnRobotBytes(robot4.data(), static_cast<int>(robot4.size()), 0.3));  // its board is in: at once
  EXPECT_EQ(p.estimator().counters().board_samples, 2);
  EXPECT_EQ(p.without_their_board_sample(), 1);
}

}  // namespace
}  // namespace csb::estimator
