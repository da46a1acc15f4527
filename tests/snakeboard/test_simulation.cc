// The gaits' effect on the board (paper Fig. 4 and Fig. 7), from rest, shape inputs.
#include "csb/snakeboard/simulation.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace csb::snakeboard {
namespace {

constexpr double kCycle = 2 * M_PI;  // common period of every Table II gait

SimulationSummary RunGait(const SinusoidalGait& gait, double duration, double incline = 0.0,
                      std::vector<Sample>* samples = nullptr, double rolling_resistance = 0.0) {
  SimulationConfig config;
  config.gait = gait;
  config.params.incline = incline;
  config.params.rolling_resistance = rolling_resistance;
  config.duration = duration;
  config.output_period = 0.01;
  return Simulate(config, [&](const Sample& s) {
    if (samples != nullptr) samples->push_back(s);
  });
}

// Mean velocity along the board axis over each cycle.
std::vector<double> AxialSpeedPerCycle(const std::vector<Sample>& samples, int cycles) {
  std::vector<double> mean(cycles, 0.0);
  std::vector<int> count(cycles, 0);
  for (const Sample& s : samples) {
    const int cycle = static_cast<int>(s.t / kCycle);
    if (cycle >= cycles) continue;
    const double th = s.state.q[kTheta];
    mean[cycle] += std::cos(th) * s.state.qd[kX] + std::sin(th) * s.state.qd[kY];
    ++count[cycle];
  }
  for (int c = 0; c < cycles; ++c) mean[c] /= count[c];
  return mean;
}

void ExpectSpeedBuildsAlongTheAxis(GaitPreset preset, double direction) {
  std::vector<Sample> samples;
  const SimulationSummary summary = RunGait(PresetGait(preset), 5 * kCycle, 0.0, &samples);
  ASSERT_EQ(summary.status, Status::kOk) << summary.message;
  const std::vector<double> speed = AxialSpeedPerCycle(samples, 5);
  for (int c = 1; c < 5; ++c) {
    EXPECT_GT(direction * speed[c], direction * speed[c - 1] + 1e-3) << GaitPresetName(preset) << " cycle " << c;
  }
  // The travel is along the board axis: sideways drift and heading change stay small.
  EXPECT_GT(std::abs(summary.displacement.x()), 10 * std::abs(summary.displacement.y()));
  EXPECT_GT(direction * summary.displacement.x(), 0.3);
  EXPECT_LT(std::abs(summary.rotation), 0.5);
}

TEST(Simulation, DriveGaitBuildsSpeedAlongTheBoardCycleAfterCycle) {
  ExpectSpeedBuildsAlongTheAxis(GaitPreset::kDriveLiterature, +1.0);  // rolls towards the front pad
  ExpectSpeedBuildsAlongTheAxis(GaitPreset::kDrive, -1.0);            // Table II phases: towards the back pad
}

TEST(Simulation, DriveDirectionReversesWithThePadPhase) {
  SinusoidalGait gait = PresetGait(GaitPreset::kDrive);
  gait.inputs[kInputPhiB].phase = gait.inputs[kInputPhiF].phase = M_PI;
  const SimulationSummary summary = RunGait(gait, 4 * kCycle);
  ASSERT_EQ(summary.status, Status::kOk);
  EXPECT_GT(summary.displacement.x(), 0.2);
}

TEST(Simulation, ParkingGaitMovesSidewaysWithoutNetRotation) {
  const SimulationSummary summary = RunGait(PresetGait(GaitPreset::kParking), 2 * kCycle);
  ASSERT_EQ(summary.status, Status::kOk) << summary.message;
  EXPECT_GT(std::abs(summary.displacement.y()), 0.5);  // board starts along world x: sideways is y
  EXPECT_LT(std::abs(summary.displacement.x()), 0.05 * std::abs(summary.displacement.y()));
  EXPECT_LT(std::abs(summary.rotation), 0.01);
}

TEST(Simulation, RotateGaitTurnsWithLittleDisplacement) {
  const SimulationSummary summary = RunGait(PresetGait(GaitPreset::kRotate), 2 * kCycle);
  ASSERT_EQ(summary.status, Status::kOk) << summary.message;
  EXPECT_GT(std::abs(summary.rotation), 3.0);
  // Less than a board length moved while turning more than half a revolution.
  EXPECT_LT(summary.displacement.norm(), 0.4);
}

TEST(Simulation, DriveGaitClimbsAndDescendsAnIncline) {
  SinusoidalGait drive = PresetGait(GaitPreset::kDriveLiterature);
  for (Sinusoid& s : drive.inputs) s.frequency = 2.0;
  const SinusoidalGait none{};
  const double slope = 0.002, duration = 30.0;
  const SimulationSummary up = RunGait(drive, duration, slope);
  const SimulationSummary rolls_back = RunGait(none, duration, slope);
  ASSERT_EQ(up.status, Status::kOk) << up.message;
  EXPECT_LT(rolls_back.displacement.x(), -1.0);  // a passive board rolls down
  EXPECT_GT(up.displacement.x(), 1.0);           // the drive gait climbs (+x is uphill)
  const SimulationSummary down = RunGait(drive, duration, -slope);
  const SimulationSummary flat = RunGait(drive, duration, 0.0);
  ASSERT_EQ(down.status, Status::kOk) << down.message;
  EXPECT_GT(down.displacement.x(), flat.displacement.x() + 1.0);  // gravity helps going down
  EXPECT_GT(flat.displacement.x(), up.displacement.x() + 1.0);
}

// Fig. 7 with the wheels' losses (Crr 0.005, tools/figures/make_snakeboard_figures.py): the slope's pull,
// g sin(0.002) = 0.02 m/s^2, is less than the rolling resistance's 0.049, so a passive board only creeps
// (v0 atanh(0.4) = 2 mm/s, the smoothing's); the drive gait at 2 rad/s no longer moves the board, at 4 rad/s it
// climbs, less far than without the losses (measured 14.4 m and 33.0 m in 30 s).
TEST(Simulation, WithRollingResistanceOnlyAFasterDriveGaitClimbs) {
  SinusoidalGait drive = PresetGait(GaitPreset::kDriveLiterature);
  for (Sinusoid& s : drive.inputs) s.frequency = 2.0;
  SinusoidalGait faster = drive;
  for (Sinusoid& s : faster.inputs) s.frequency = 4.0;
  const double slope = 0.002, duration = 30.0, crr = 0.005;
  const SimulationSummary passive = RunGait(SinusoidalGait{}, duration, slope, nullptr, crr);
  const SimulationSummary slow = RunGait(drive, duration, slope, nullptr, crr);
  const SimulationSummary up = RunGait(faster, duration, slope, nullptr, crr);
  const SimulationSummary up_lossless = RunGait(faster, duration, slope);
  ASSERT_EQ(up.status, Status::kOk) << up.message;
  EXPECT_NEAR(passive.displacement.x(), -0.005 * std::atanh(std::tan(slope) / crr) * duration, 0.005);
  EXPECT_LT(std::abs(slow.displacement.x()), 0.5);
  EXPECT_GT(up.displacement.x(), 10.0);
  EXPECT_LT(up.displacement.x(), 0.6 * up_lossless.displacement.x());
}

TEST(Simulation, TorqueInputOfTableTwoReachesTheSingularityWithAClearStatus) {
  // Table II's 0.3 as a torque on a 0.0013 kg m^2 pad: the pads spin through pi/2 within about a second.
  SimulationConfig config;
  config.mode = InputMode::kTorque;
  config.gait = PresetGait(GaitPreset::kDrive);
  config.gait.inputs[kInputPhiF].amplitude = 0.3;  // both pads the same way, so both reach pi/2 together
  config.duration = 10.0;
  const SimulationSummary summary = Simulate(config, {});
  EXPECT_EQ(summary.status, Status::kSingularConfiguration);
  EXPECT_LT(summary.t_end, 10.0);
  EXPECT_NE(summary.message.find("singular"), std::string::npos);
  EXPECT_TRUE(summary.final_state.q.allFinite());
}

TEST(Simulation, RejectsBadConfiguration) {
  SimulationConfig config;
  config.dt = 0.0;
  EXPECT_NE(ValidateConfig(config), "");
  config.dt = 1e-3;
  config.params.Jw = -1.0;
  EXPECT_NE(ValidateConfig(config).find("Jw"), std::string::npos);
  config.params = Parameters{};
  config.initial[3] = NAN;
  EXPECT_NE(ValidateConfig(config), "");
  EXPECT_EQ(Simulate(config, {}).status, Status::kInvalidParameters);
}

}  // namespace
}  // namespace csb::snakeboard
