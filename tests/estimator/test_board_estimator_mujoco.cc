// The board filter with the shipped config against the MuJoCo board (models/scene_board.xml, loaded with Cassie's
// weight) riding a sustained
// turn: the wheel speeds, pad angles and gyro are the simulator's, so a geometry or radius that does not match the
// model shows as heading drift, which is what dead-reckons the board off its path.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include <cmath>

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

// Rolls the board at 0.5 m/s with its pads held at -phi (back) and +phi (front) for `seconds`, the filter fed at
// 1 kHz from the start of the turn; returns the estimated heading minus the true one at the end.
double HeadingDriftInATurn(double phi, double seconds) {
  const EstimatorConfig c = LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH);
  std::string error;
  const MjModelPtr m = test_support::LoadLoadedBoard(CSB_SNAKEBOARD_XML, CSB_RIDING_SCENE_XML, &error);
  EXPECT_TRUE(m) << error;
  if (!m) return NAN;
  const MjDataPtr d = MakeMjData(m.get());
  const BoardIndex ix = Index(m.get());
  const double pad_angle[2] = {-phi, phi};
  auto hold_pads = [&] {  // stiff pad servos: the angles are the test's input, not part of what is estimated
    for (int i = 0; i < 2; ++i) d->qpos[ix.pad_qpos[i]] = pad_angle[i], d->qvel[ix.pad_dof[i]] = 0.0;
  };
  hold_pads();
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());  // settle on the wheels
  d->qvel[ix.board_dof + 1] = 0.5;                           // along the board (world +y in the default pose)
  for (int i = 0; i < 2000; ++i) hold_pads(), mj_step(m.get(), d.get());  // wheels spin up, the turn sets in

  BoardEstimator filter(c.board, c.board_noise);
  filter.Reset(Eigen::Vector3d(d->qpos[ix.board_qpos], d->qpos[ix.board_qpos + 1], BoardYaw(d.get(), ix)));
  const int steps = static_cast<int>(std::lround(seconds / m->opt.timestep));
  for (int i = 0; i <= steps; ++i) {
    if (i % 2 == 0) {
      BoardSample s;
      s.utime = static_cast<int64_t>(std::llround(d->time * 1e6));
      s.seq = i / 2;
      s.pad_angle_back = d->qpos[ix.pad_qpos[0]];
      s.pad_angle_front = d->qpos[ix.pad_qpos[1]];
      for (int w = 0; w < 4; ++w) s.wheel_speed[w] = d->qvel[ix.wheel_dof[w]];
      for (int a = 0; a < 3; ++a) s.gyro[a] = d->sensordata[ix.gyro_adr + a];
      filter.Update(s);
    }
    hold_pads();
    mj_step(m.get(), d.get());
  }
  return std::remainder(filter.theta() - BoardYaw(d.get(), ix), 2.0 * M_PI);
}

TEST(BoardEstimatorOnMujoco, HeadingHoldsThroughASustainedTurn) {
  // About 0.37 rad/s for 10 s: 3.7 rad of turn, two thirds of a circle of 1.35 m radius.
  const double drift = HeadingDriftInATurn(0.1, 10.0);
  EXPECT_LT(std::abs(drift), 0.01) << "estimated minus true heading " << drift << " rad";
}

}  // namespace
}  // namespace csb::estimator
