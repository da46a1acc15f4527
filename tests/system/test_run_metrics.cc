// The scenario report's figures on synthetic message streams: peaks between two report samples are caught, QP
// failures are counted apart from fallbacks, a fall splits the figures, windows that never happened are null.
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/cassie_joints.h>

#include "run_metrics.h"
#include "timeseries_csv.h"
#include "scenario_runner.h"
#include "temp_path.h"

namespace csb::scenario {
namespace {

constexpr int64_t kTickUs = 500;  // 2 kHz

// Cassie upright on a board rolling at `speed` along its heading theta, all four points loaded with 100 N and a
// tangential force giving the friction ratio `ratio`.
int64_t SeqAt(int64_t utime) { return utime / kTickUs; }

ground_truth_t Truth(int64_t utime, double speed, double ratio = 0.1, double theta = M_PI / 2) {
  ground_truth_t t{};
  t.utime = utime;
  t.sample_seq = SeqAt(utime);
  t.pelvis_position[2] = 1.0;
  t.pelvis_orientation[0] = 1.0;
  t.board_planar[2] = theta;
  t.board_planar_rate[0] = speed * std::cos(theta);
  t.board_planar_rate[1] = speed * std::sin(theta);
  for (int i = 0; i < 4; ++i) {
    t.foot_force[3 * i] = 100.0 * ratio;
    t.foot_force[3 * i + 2] = 100.0;
    t.foot_in_contact[i] = true;
  }
  return t;
}

controller_debug_t Debug(int64_t utime, int8_t qp_status = 0, double ratio = 0.2, double fn = 50.0) {
  controller_debug_t d{};
  d.utime = utime;
  d.sample_seq = SeqAt(utime);
  d.qp_status = qp_status;
  for (int i = 0; i < 4; ++i) d.friction_ratio[i] = ratio, d.normal_force[i] = fn;
  return d;
}

motor_command_t Command(int64_t utime, double torque_ratio) {
  motor_command_t c{};
  c.utime = utime;
  c.sample_seq = SeqAt(utime);
  for (int k = 0; k < kNumMotors; ++k) c.torque[k] = torque_ratio * kMotorTorqueLimit[k];
  return c;
}

ScenarioSpec Velocity(double duration_s) {
  ScenarioSpec s = NamedScenario("velocity");
  s.duration_s = duration_s;
  return s;
}

// Plays `seconds` of ticks at a constant speed; `at_tick` may alter each tick's messages.
template <typename F>
void Play(MetricsAccumulator* m, int64_t from_us, double seconds, double speed, F at_tick) {
  for (int64_t u = from_us; u < from_us + static_cast<int64_t>(seconds * 1e6); u += kTickUs) {
    ground_truth_t t = Truth(u, speed);
    controller_debug_t d = Debug(u);
    motor_command_t c = Command(u, 0.3);
    at_tick(u, &t, &d, &c);
    m->OnTruth(t);
    m->OnCommand(c);
    m->OnDebug(d);
  }
}
void Play(MetricsAccumulator* m, int64_t from_us, double seconds, double speed) {
  Play(m, from_us, seconds, speed, [](int64_t, ground_truth_t*, controller_debug_t*, motor_command_t*) {});
}

TEST(RunMetrics, PeaksBetweenReportSamplesAreCaught) {
  MetricsAccumulator m(Velocity(2.0));
  // One tick, off the 10 ms sample grid, with a friction ratio, a QP ratio and a torque far above the rest.
  Play(&m, 0, 2.0, 0.5, [](int64_t u, ground_truth_t* t, controller_debug_t* d, motor_command_t* c) {
    if (u != 1001500) return;
    *t = Truth(u, 0.5, 0.7);
    *d = Debug(u, 0, 0.55, 21.0);
    *c = Command(u, 0.9);
  });
  m.Finish(1.0);
  const ContactFigures& f = m.metrics().upright;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f.friction_ratio_max_true[i].value(), 0.7, 1e-9);
    EXPECT_NEAR(f.friction_ratio_max_solved[i].value(), 0.55, 1e-9);
  }
  EXPECT_NEAR(f.normal_force_min_solved.value(), 21.0, 1e-9);
  EXPECT_NEAR(f.torque_limit_ratio_max.value(), 0.9, 1e-9);
  EXPECT_EQ(f.debug_messages, 4000);
  EXPECT_EQ(f.commands, 4000);
}

TEST(RunMetrics, QpFallbacksAndFailuresAreCountedApart) {
  MetricsAccumulator m(Velocity(1.0));
  Play(&m, 0, 1.0, 0.5, [](int64_t u, ground_truth_t*, controller_debug_t* d, motor_command_t*) {
    if (u % 100000 == 500) d->qp_status = 1;  // 10 fallbacks
    if (u % 250000 == 1000) d->qp_status = 2;  // 4 failures
  });
  m.Finish(1.0);
  EXPECT_EQ(m.metrics().upright.qp_fallbacks, 10);
  EXPECT_EQ(m.metrics().upright.qp_failures, 4);
}

TEST(RunMetrics, SlipIsCountedInEpisodesAndTimeAtTheCone) {
  ScenarioSpec spec = Velocity(3.0);
  spec.friction_coefficient = 0.8;
  MetricsAccumulator m(spec);
  // Two episodes at the cone (0.98 mu = 0.784): 0.1 s from 1.0 s and 0.2 s from 2.0 s.
  Play(&m, 0, 3.0, 0.5, [](int64_t u, ground_truth_t* t, controller_debug_t*, motor_command_t*) {
    if ((u >= 1000000 && u < 1100000) || (u >= 2000000 && u < 2200000)) *t = Truth(u, 0.5, 0.79);
  });
  m.Finish(1.0);
  const ContactFigures& f = m.metrics().upright;
  EXPECT_EQ(f.slip_events, 2);
  EXPECT_NEAR(f.slip_time_s, 0.3, 2e-3);
  ASSERT_EQ(f.slip_episodes.size(), 2u);
  EXPECT_NEAR(f.slip_episodes[0][0], 1.0, 1e-9);
  EXPECT_NEAR(f.slip_episodes[0][1], 1.0995, 1e-9);
  EXPECT_NEAR(f.slip_episodes[1][0], 2.0, 1e-9);
  EXPECT_NEAR(f.slip_episodes[1][1], 2.1995, 1e-9);
  EXPECT_NEAR(f.friction_exceed_time_s.value(), 1.0, 1e-9);
  EXPECT_FALSE(m.metrics().after_fall.has_value());
}

TEST(RunMetrics, AFallSplitsTheFiguresAndTheWindowEndsAtIt) {
  MetricsAccumulator m(Velocity(30.0));
  Play(&m, 0, 12.0, 0.5);
  // At 12 s the pelvis drops 0.4 m (a fall); after it the feet slide and the board rolls on at 2 m/s.
  Play(&m, 12000000, 1.0, 2.0, [](int64_t u, ground_truth_t* t, controller_debug_t* d, motor_command_t*) {
    *t = Truth(u, 2.0, 0.79);
    t->pelvis_position[2] = 0.6;
    d->qp_status = 2;
  });
  m.Finish(1.0);
  const RunMetrics& r = m.metrics();
  ASSERT_TRUE(r.fell);
  EXPECT_NEAR(r.fall_time_s.value(), 12.0, 1e-9);
  EXPECT_EQ(r.upright.slip_events, 0);
  EXPECT_EQ(r.upright.qp_failures, 0);
  EXPECT_NEAR(r.upright.friction_ratio_max_true[0].value(), 0.1, 1e-9);
  ASSERT_TRUE(r.after_fall.has_value());
  EXPECT_EQ(r.after_fall->slip_events, 1);
  EXPECT_EQ(r.after_fall->qp_failures, 2000);
  EXPECT_NEAR(r.after_fall->duration_s, 1.0, 1e-3);
  // The speed window is the 10 s before the fall: the 2 m/s after it is not in it.
  EXPECT_NEAR(r.speed_window_start_s.value(), 2.0, 1e-9);
  EXPECT_NEAR(r.mean_speed_last_10s.value(), 0.5, 1e-9);
  EXPECT_NEAR(r.speed_rms_error_last_10s.value(), 0.0, 1e-9);
}

TEST(RunMetrics, ARunShorterThanItsWindowHasNoWindowAndAnUnreachedSpeedHasNoRiseTime) {
  ScenarioSpec spec = Velocity(30.0);
  spec.desired_speed = 0.5;
  MetricsAccumulator m(spec);
  Play(&m, 0, 5.0, 0.2);  // never reaches 0.45 m/s, and only 5 s of run
  m.Finish(1.0);
  const YAML::Node j = YAML::Load(m.ToJson());
  EXPECT_TRUE(j["rise_time_s"].IsNull());
  EXPECT_TRUE(j["speed_rms_error_after_rise"].IsNull());
  EXPECT_TRUE(j["mean_speed_last_10s"].IsNull());
  EXPECT_TRUE(j["speed_rms_error_last_10s"].IsNull());
  EXPECT_TRUE(j["fall_time_s"].IsNull());
  EXPECT_TRUE(j["after_fall"].IsNull());
  EXPECT_FALSE(j["fell"].as<bool>());
}

TEST(RunMetrics, FiguresOfAMessageThatNeverCameAreNull) {
  MetricsAccumulator m(NamedScenario("stand"));
  for (int64_t u = 0; u < 2000000; u += kTickUs) m.OnTruth(Truth(u, 0.0));  // no debug, no command
  m.Finish(1.0);
  const YAML::Node j = YAML::Load(m.ToJson());
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(j["friction_ratio_max_solved"][i].IsNull());
  EXPECT_TRUE(j["normal_force_min_solved"].IsNull());
  EXPECT_TRUE(j["torque_limit_ratio_max"].IsNull());
  EXPECT_EQ(j["debug_messages"].as<int>(), 0);
  EXPECT_NEAR(j["normal_force_min_true"].as<double>(), 100.0, 1e-9);
}

// A lockstep-like stream: the truth of sample k + 6 comes before the estimates, command and debug of sample k, and
// every part names its sample in its values (board x, the estimate's offset from it, torque, lean).
void PlayAhead(MetricsAccumulator* m, int64_t samples, int64_t lost_command_seq) {
  constexpr int64_t kAhead = 6;
  auto truth = [](int64_t k) {
    ground_truth_t t = Truth(k * kTickUs, 0.5);
    t.board_planar[0] = 0.001 * k;
    return t;
  };
  for (int64_t k = 0; k < kAhead; ++k) m->OnTruth(truth(k));
  for (int64_t k = 0; k < samples; ++k) {
    if (k + kAhead < samples) m->OnTruth(truth(k + kAhead));
    board_state_t b{};
    b.sample_seq = k;
    b.x = 0.001 * k + 0.01;
    b.y = 0.0;
    b.theta = M_PI / 2;
    b.speed = 0.5 + 0.02;
    robot_state_t r{};
    r.sample_seq = k;
    r.pelvis_orientation[0] = 1.0;
    m->OnBoardEstimate(b);
    m->OnRobotEstimate(r);
    motor_command_t c = Command(k * kTickUs, 0.0);
    c.torque[0] = 0.01 * k;
    if (k != lost_command_seq) m->OnCommand(c);
    controller_debug_t d = Debug(k * kTickUs);
    d.lean_angle = 1e-5 * k;
    m->OnDebug(d);
  }
}

std::string Printed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

TEST(RunMetrics, EachRowTakesTheEstimateCommandAndDebugOfItsOwnSample) {
  const std::string csv = csb::test::TempPath("paired_rows.csv");
  MetricsAccumulator m(Velocity(1.0));
  ASSERT_TRUE(m.OpenCsv(csv));
  PlayAhead(&m, 2000, 20 * 40);  // the command of the row at 0.4 s is lost
  m.Finish(1.0);
  auto columns = ReadColumns(csv);
  ASSERT_EQ(columns["t"].size(), 100u);  // 1 s of 10 ms rows
  for (size_t row = 0; row < 100; ++row) {
    const int64_t k = static_cast<int64_t>(row) * 20;
    EXPECT_EQ(columns["x"][row], Printed("%.5f", 0.001 * k)) << row;
    EXPECT_EQ(columns["est_x"][row], Printed("%.5f", 0.001 * k + 0.01)) << "row " << row;
    EXPECT_EQ(columns["lean"][row], Printed("%.5f", 1e-5 * k)) << "row " << row;
    if (row == 40) {
      for (int motor = 0; motor < kNumMotors; ++motor)
        EXPECT_EQ(columns["tau_" + std::to_string(motor)][row], "") << "row 40 had no command, motor " << motor;
    } else {
      EXPECT_EQ(columns["tau_0"][row], Printed("%.3f", 0.01 * k)) << "row " << row;
    }
  }
  EXPECT_EQ(m.collation().samples, 2000);
  EXPECT_EQ(m.collation().without_command, 1);
  EXPECT_EQ(m.collation().without_robot_estimate + m.collation().without_board_estimate, 0);
  // The estimate judged against its own sample's truth: the speed offset exactly, the position 0.01 m.
  EXPECT_NEAR(m.metrics().estimator_speed_rms_error.value(), 0.02, 1e-12);
  EXPECT_NEAR(m.metrics().estimator_position_drift.value(), 0.01, 1e-12);
  const YAML::Node j = YAML::Load(m.ToJson());
  EXPECT_EQ(j["collation"]["without_command"].as<int>(), 1);
  EXPECT_EQ(j["commands"].as<int>(), 1999);
  std::remove(csv.c_str());
}

TEST(RunMetrics, RowsWhoseEstimatesNeverCameHaveEmptyCellsAndNoEstimatorFigures) {
  const std::string csv = csb::test::TempPath("unpaired_rows.csv");
  MetricsAccumulator m(Velocity(1.0));
  ASSERT_TRUE(m.OpenCsv(csv));
  Play(&m, 0, 1.0, 0.5);  // truth, commands and debug, no estimate
  m.Finish(1.0);
  auto columns = ReadColumns(csv);
  ASSERT_EQ(columns["est_speed"].size(), 100u);
  for (const std::string& cell : columns["est_speed"]) EXPECT_EQ(cell, "");
  EXPECT_NE(columns["tau_9"][50], "");
  EXPECT_EQ(m.collation().without_board_estimate, 2000);
  const YAML::Node j = YAML::Load(m.ToJson());
  EXPECT_TRUE(j["estimator_speed_rms_error"].IsNull());
  EXPECT_TRUE(j["estimator_pelvis_velocity_rms_error"].IsNull());
  std::remove(csv.c_str());
}

TEST(RunMetrics, SpeedIsSignedAlongTheBoardsHeading) {
  // Heading +y, rolling towards -y: backwards.
  EXPECT_NEAR(SignedBoardSpeed(Truth(0, -0.3)), -0.3, 1e-12);
  // Heading 30 degrees, rolling forward at 0.4 m/s.
  EXPECT_NEAR(SignedBoardSpeed(Truth(0, 0.4, 0.1, M_PI / 6)), 0.4, 1e-12);
  MetricsAccumulator m(Velocity(12.0));
  Play(&m, 0, 12.0, -0.5);  // a board running away backwards is slow, not fast
  m.Finish(1.0);
  EXPECT_NEAR(m.metrics().mean_speed_last_10s.value(), -0.5, 1e-9);
  EXPECT_FALSE(m.metrics().rise_time_s.has_value());
}

TEST(RunMetrics, ARideAskedBackwardsRisesWhenItRollsBackwardsFastEnough) {
  ScenarioSpec spec = Velocity(12.0);
  spec.desired_speed = -0.5;
  MetricsAccumulator backwards(spec);
  Play(&backwards, 0, 2.0, -0.3);
  Play(&backwards, 2000000, 10.0, -0.46);  // 92 % of the asked speed, the right way, from 2 s
  backwards.Finish(1.0);
  ASSERT_TRUE(backwards.metrics().rise_time_s.has_value());
  EXPECT_NEAR(*backwards.metrics().rise_time_s, 2.0, 0.01);
  EXPECT_NEAR(backwards.metrics().speed_rms_error_after_rise.value(), 0.04, 1e-3);

  MetricsAccumulator forwards(spec);
  Play(&forwards, 0, 12.0, 0.5);  // as fast, the wrong way
  forwards.Finish(1.0);
  EXPECT_FALSE(forwards.metrics().rise_time_s.has_value());
}

}  // namespace
}  // namespace csb::scenario

namespace csb::scenario {
namespace {

TEST(SummaryLine, AFallGivesItsTimeAndAMissedDeadlineIsNeverHidden) {
  RunnerOptions o;
  o.out_dir = "reports/x";
  RunMetrics m;
  m.sim_time_s = 2.5;
  m.fell = true;
  m.fall_time_s = 1.5125;
  m.simulated_steps = 4000;
  std::string line = SummaryLine(NamedScenario("sinusoid"), o, m);
  EXPECT_NE(line.find("FELL at 1.51 s"), std::string::npos) << line;
  EXPECT_EQ(line.find("stayed up"), std::string::npos) << line;
  // Real time with a quarter of the commands late: the line says so next to "stayed up".
  o.realtime = true;
  m.fell = false;
  m.fall_time_s.reset();
  m.late_commands = 1000;
  m.realtime_overruns = 20;
  m.missed_deadlines = 1020;
  line = SummaryLine(NamedScenario("stand"), o, m);
  EXPECT_NE(line.find("stayed up"), std::string::npos) << line;
  EXPECT_NE(line.find("missed deadlines 1020"), std::string::npos) << line;
  EXPECT_NE(line.find("late commands 1000 (25.0 % of 4000 steps)"), std::string::npos) << line;
  EXPECT_NE(line.find("the loop missed deadlines"), std::string::npos) << line;
}

}  // namespace
}  // namespace csb::scenario
