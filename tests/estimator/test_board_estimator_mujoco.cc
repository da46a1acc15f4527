// The board filter with the shipped config against the MuJoCo board (models/scene_board.xml, loaded with Cassie's
// weight) riding a sustained turn, and rolling straight with a pad swinging as the drive gait swings it: the wheel
// speeds, pad angles and gyro are the simulator's, so a geometry or radius that does not match the model shows as
// heading drift, which is what dead-reckons the board off its path.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "csb/estimator/board_estimator.h"
#include "csb/estimator/estimator_config.h"
#include "loaded_mujoco_board.h"

namespace csb::estimator {
namespace {

struct BoardIndex {
  int board_qpos, board_dof, pad_qpos[2], pad_dof[2], wheel_dof[4], gyro_adr;
};

BoardIndex Index(const mjModel* m) {
  auto joint = [m](const char* name) { return mj_name2id(m, mjOBJ_JOINT, name); };
  BoardIndex ix{};
  ix.board_qpos = m->jnt_qposadr[joint("board")];
  ix.board_dof = m->jnt_dofadr[joint("board")];
  const char* pads[2] = {"pad_back", "pad_front"};
  for (int i = 0; i < 2; ++i) {
    ix.pad_qpos[i] = m->jnt_qposadr[joint(pads[i])];
    ix.pad_dof[i] = m->jnt_dofadr[joint(pads[i])];
  }
  const char* wheels[4] = {"wheel_back_left", "wheel_back_right", "wheel_front_left", "wheel_front_right"};
  for (int i = 0; i < 4; ++i) ix.wheel_dof[i] = m->jnt_dofadr[joint(wheels[i])];
  ix.gyro_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "board_gyro")];
  return ix;
}

double BoardYaw(const mjData* d, const BoardIndex& ix) {
  const mjtNum* q = d->qpos + ix.board_qpos + 3;
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

// Pad angles (back, front) and their rates at time t, s.
using PadMotion = std::function<void(double t, double angle[2], double rate[2])>;

// Rolls the board at 0.5 m/s with its pads moved as `pads` says for `seconds`, the filter fed at 1 kHz; returns the
// estimated heading minus the true one at the end.
// With standstill_s > 0 the board first stands that long with the filter running, then is pushed to 0.5 m/s in
// 1 s; the board gyro reads gyro_bias (rad/s) too much; *bias_error: the filter's bias minus it at the end.
double HeadingDrift(const PadMotion& pads, double seconds, double standstill_s = 0.0, double gyro_bias = 0.0,
                    double* bias_error = nullptr);

// With its pads held at -phi (back) and +phi (front): a sustained turn.
double HeadingDriftInATurn(double phi, double seconds) {
  return HeadingDrift([phi](double, double angle[2], double rate[2]) {
    angle[0] = -phi, angle[1] = phi, rate[0] = rate[1] = 0.0;
  }, seconds);
}

double HeadingDrift(const PadMotion& pads, double seconds, double standstill_s, double gyro_bias,
                    double* bias_error) {
  const EstimatorConfig c = LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH);
  std::string error;
  const MjModelPtr m = test_support::LoadLoadedBoard(CSB_SNAKEBOARD_XML, CSB_RIDING_SCENE_XML, &error);
  EXPECT_TRUE(m) << error;
  if (!m) return NAN;
  const MjDataPtr d = MakeMjData(m.get());
  const BoardIndex ix = Index(m.get());
  double motion_start = 1.0e9;  // the pads move from here on; before it they hold their first angles, still
  auto hold_pads = [&] {  // stiff pad servos: the angles are the test's input, not part of what is estimated
    double angle[2] = {0, 0}, rate[2] = {0, 0};
    pads(std::max(0.0, d->time - motion_start), angle, rate);
    if (d->time < motion_start) rate[0] = rate[1] = 0.0;  // held still until the motion starts
    for (int i = 0; i < 2; ++i) d->qpos[ix.pad_qpos[i]] = angle[i], d->qvel[ix.pad_dof[i]] = rate[i];
  };
  BoardEstimator filter(c.board, c.board_noise);
  int64_t seq = 0;
  auto feed = [&] {
    BoardSample s;
    s.utime = static_cast<int64_t>(std::llround(d->time * 1e6));
    s.seq = seq++;
    s.pad_angle_back = d->qpos[ix.pad_qpos[0]];
    s.pad_angle_front = d->qpos[ix.pad_qpos[1]];
    for (int w = 0; w < 4; ++w) s.wheel_speed[w] = d->qvel[ix.wheel_dof[w]];
    for (int a = 0; a < 3; ++a) s.gyro[a] = d->sensordata[ix.gyro_adr + a];
    s.gyro.z() += gyro_bias;
    filter.Update(s);
  };
  // `steps` simulator steps with the pads held, the filter fed every second one (1 kHz) when `feeding`.
  auto run = [&](int steps, bool feeding) {
    for (int i = 0; i < steps; ++i) {
      if (feeding && i % 2 == 0) feed();
      hold_pads();
      mj_step(m.get(), d.get());
    }
  };
  auto start_filter = [&] {
    filter.Reset(Eigen::Vector3d(d->qpos[ix.board_qpos], d->qpos[ix.board_qpos + 1], BoardYaw(d.get(), ix)));
  };
  const int standstill_steps = static_cast<int>(std::lround(standstill_s / m->opt.timestep));
  hold_pads();
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());  // settle on the wheels
  if (standstill_steps > 0) {
    // Standing first, as the robot does before it rides, with the filter running; then pushed to 0.5 m/s in 1 s.
    start_filter();
    run(standstill_steps, true);
    motion_start = d->time;
    const int board_body = m->jnt_bodyid[mj_name2id(m.get(), mjOBJ_JOINT, "board")];
    d->xfrc_applied[6 * board_body + 1] = 0.5 * mj_getTotalmass(m.get());  // 0.5 m/s^2 along the board
    run(2000, true);
    d->xfrc_applied[6 * board_body + 1] = 0.0;
  } else {
    motion_start = d->time;
    d->qvel[ix.board_dof + 1] = 0.5;  // along the board (world +y in the default pose)
    run(2000, false);                 // wheels spin up, the turn sets in
    start_filter();
  }
  run(static_cast<int>(std::lround(seconds / m->opt.timestep)) + 1, true);
  if (bias_error != nullptr) *bias_error = filter.gyro_bias() - gyro_bias;
  return std::remainder(filter.theta() - BoardYaw(d.get(), ix), 2.0 * M_PI);
}

TEST(BoardEstimatorOnMujoco, HeadingHoldsThroughASustainedTurn) {
  // About 0.37 rad/s for 10 s: 3.7 rad of turn, two thirds of a circle of 1.35 m radius.
  const double drift = HeadingDriftInATurn(0.1, 10.0);
  EXPECT_LT(std::abs(drift), 0.01) << "estimated minus true heading " << drift << " rad";
}

// The drive gait's swing of the front pad (2 a_p = 0.26 rad at w = 8 rad/s) on a board rolling straight, after 2 s
// of standing on a board gyro 0.3 deg/s off: standing, the still wheels teach the bias; rolling, the swinging pad's
// wheels are off the model by a yaw rate that does not average out (measured: 4.5e-3 rad/s in the front wheels'
// difference), which a bias still to be learned (the filter started rolling) took up: 0.004 to 0.014 rad in 10 s.
TEST(BoardEstimatorOnMujoco, HeadingHoldsWhileThePadSwingsAfterStanding) {
  double bias_error = NAN;
  const double drift = HeadingDrift([](double t, double angle[2], double rate[2]) {
    angle[0] = rate[0] = 0.0;
    angle[1] = 0.26 * std::sin(8.0 * t);
    rate[1] = 0.26 * 8.0 * std::cos(8.0 * t);
  }, 10.0, 2.0, 0.005, &bias_error);
  EXPECT_LT(std::abs(drift), 0.003) << "estimated minus true heading " << drift << " rad";
  EXPECT_LT(std::abs(bias_error), 1e-4) << "the gyro bias is learned standing";
}

}  // namespace
}  // namespace csb::estimator
