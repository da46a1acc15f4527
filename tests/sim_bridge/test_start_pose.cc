// The start pose: the standing stance solved at the scene's origin is carried, board and Cassie together, to another
// position and heading, with the rider's stance on the board unchanged and the wheels still on the ground.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <csb/geometry.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"

namespace csb {
namespace {

const std::string kScene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";

std::unique_ptr<CassieBoardSim> StandingAt(bool place, double x, double y, double heading) {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  EXPECT_TRUE(sim) << error;
  if (!sim) return nullptr;
  if (place) sim->SetStartPose(x, y, heading);
  EXPECT_TRUE(sim->ResetToStandingPose(&error)) << error;
  return sim;
}

TEST(StartPose, BoardAndCassieStartThereTogether) {
  auto origin = StandingAt(false, 0, 0, 0);
  auto moved = StandingAt(true, 1.5, -2.0, -0.7854);
  ASSERT_TRUE(origin && moved);
  ground_truth_t a{}, b{};
  origin->ReadGroundTruth(&a);
  moved->ReadGroundTruth(&b);
  EXPECT_NEAR(a.board_planar[2], M_PI / 2, 1e-3) << "the scene's own heading";
  EXPECT_NEAR(b.board_planar[0], 1.5, 1e-9);
  EXPECT_NEAR(b.board_planar[1], -2.0, 1e-9);
  EXPECT_NEAR(b.board_planar[2], -0.7854, 1e-9);
  // The rider relative to the board: psi, the pads and the pelvis's offset from the board, turned with it.
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(b.board_planar[i], a.board_planar[i], 1e-9) << "planar " << i;
  const double turn = -0.7854 - a.board_planar[2];
  const double ax = a.pelvis_position[0] - a.board_position[0], ay = a.pelvis_position[1] - a.board_position[1];
  EXPECT_NEAR(b.pelvis_position[0] - b.board_position[0], std::cos(turn) * ax - std::sin(turn) * ay, 1e-9);
  EXPECT_NEAR(b.pelvis_position[1] - b.board_position[1], std::sin(turn) * ax + std::cos(turn) * ay, 1e-9);
  EXPECT_NEAR(b.pelvis_position[2], a.pelvis_position[2], 1e-9);
  EXPECT_NEAR(b.board_position[2], a.board_position[2], 1e-9) << "the wheels on the ground";
  for (int i = 0; i < 14; ++i) EXPECT_NEAR(b.joint_position[i], a.joint_position[i], 1e-9) << "joint " << i;
  // And it settles there as at the origin (flat ground: the dynamics do not depend on where or which way).
  for (int k = 0; k < 40; ++k) origin->Step(), moved->Step();  // 20 ms
  origin->ReadGroundTruth(&a);
  moved->ReadGroundTruth(&b);
  EXPECT_NEAR(b.pelvis_position[2], a.pelvis_position[2], 1e-6);
  EXPECT_NEAR(WrapAngle(b.board_planar[2] - a.board_planar[2]), turn, 1e-5);
  // (MuJoCo picks each contact's tangent directions from the world axes: turned, the contacts differ slightly.)
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(b.board_planar[i], a.board_planar[i], 1e-4) << "planar " << i;
  for (int p = 0; p < 4; ++p) EXPECT_NEAR(b.foot_force[3 * p + 2], a.foot_force[3 * p + 2], 0.5) << "foot " << p;
}

}  // namespace
}  // namespace csb
