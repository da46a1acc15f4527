// The feet's bindings (models/bindings.xml, foot_bindings.h): engaged at the standing pose without moving the feet,
// holding a foot on its pad against a pull that lifts it off without them, and breaking for good above their
// strength. The pull is a force on the pelvis, the torques zero (the legs hang from it).
#include "csb/cassie_board_sim/foot_bindings.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "csb/cassie_board_sim/model_variation.h"

namespace csb {
namespace {

const std::string kScene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";

std::unique_ptr<CassieBoardSim> Standing(double strength) {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  EXPECT_TRUE(sim) << error;
  if (!sim) return nullptr;
  ModelVariation v;
  v.binding_strength = strength;
  EXPECT_TRUE(sim->ApplyVariation(v, &error)) << error;
  EXPECT_TRUE(sim->ResetToStandingPose(&error)) << error;
  return sim;
}

// Largest violation of the bindings' rows as MuJoCo computes it (efc_pos), and how many rows there are.
double BindingViolation(const CassieBoardSim& sim, int* rows) {
  const mjModel* m = sim.model();
  const mjData* d = const_cast<CassieBoardSim&>(sim).data();
  double worst = 0;
  *rows = 0;
  for (int r = 0; r < d->nefc; ++r) {
    const char* name = mj_id2name(m, mjOBJ_EQUALITY, d->efc_id[r]);
    if (d->efc_type[r] != mjCNSTR_EQUALITY || !name || std::string(name).rfind("binding_", 0) != 0) continue;
    ++*rows;
    worst = std::fmax(worst, std::fabs(d->efc_pos[r]));
  }
  return worst;
}

// Height of the left foot's body above the front pad's top, m.
double LeftFootAbovePad(CassieBoardSim& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  const int foot = mj_name2id(m, mjOBJ_BODY, "left_foot");
  const int pad = mj_name2id(m, mjOBJ_BODY, "pad_front");
  return d->xpos[3 * foot + 2] - d->xpos[3 * pad + 2];
}

// Steps `seconds` with the pelvis pulled up by `lift` N on top of nothing else.
void PullUp(CassieBoardSim* sim, double lift, double seconds) {
  sim->SetPelvisForce(0, 0, lift);
  for (int k = 0; k < static_cast<int>(seconds / 0.0005); ++k) sim->Step();
}

TEST(FootBindings, EngageWhereTheFeetStandAndAreOffByDefault) {
  auto bound = Standing(600);
  ASSERT_TRUE(bound);
  EXPECT_TRUE(bound->bindings().engaged(0) && bound->bindings().engaged(1));
  EXPECT_DOUBLE_EQ(bound->bindings().strength(), 600);
  int rows = 0;
  EXPECT_LT(BindingViolation(*bound, &rows), 1e-9);
  EXPECT_EQ(rows, 12);  // four points of three rows
  auto free = Standing(std::nan(""));  // the scene's own strength, 0
  ASSERT_TRUE(free);
  EXPECT_FALSE(free->bindings().engaged(0) || free->bindings().engaged(1));
  BindingViolation(*free, &rows);
  EXPECT_EQ(rows, 0);
}

TEST(FootBindings, HoldTheFeetOnThePadsAgainstAPullThatLiftsThemOffWithout) {
  // 450 N up against Cassie's 33 kg (324 N) and the board's 3.3 kg: without bindings the robot leaves the board.
  auto free = Standing(0);
  auto bound = Standing(2000);
  ASSERT_TRUE(free && bound);
  const double h0 = LeftFootAbovePad(*bound);
  PullUp(free.get(), 450, 0.3);
  PullUp(bound.get(), 450, 0.3);
  EXPECT_GT(LeftFootAbovePad(*free) - h0, 0.05);
  EXPECT_LT(std::fabs(LeftFootAbovePad(*bound) - h0), 0.005);
  EXPECT_EQ(bound->bindings().releases(), 0);
  EXPECT_GT(bound->bindings().peak_force(), 20.0);  // the bindings carried the board's weight at least
}

TEST(FootBindings, BreakForGoodAboveTheirStrength) {
  auto weak = Standing(30);  // the board hangs from the feet with 16 N each; the pull's jerk is more
  ASSERT_TRUE(weak);
  const double h0 = LeftFootAbovePad(*weak);
  PullUp(weak.get(), 1500, 0.3);
  EXPECT_EQ(weak->bindings().releases(), 2);
  EXPECT_FALSE(weak->bindings().engaged(0) || weak->bindings().engaged(1));
  EXPECT_GT(LeftFootAbovePad(*weak) - h0, 0.05);
  EXPECT_GT(weak->bindings().peak_force(), 15.0);  // past half the strength at a point
}

TEST(FootBindings, StrengthOutOfRangeIsRefused) {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  ASSERT_TRUE(sim) << error;
  ModelVariation v;
  v.binding_strength = -1;
  EXPECT_FALSE(sim->ApplyVariation(v, &error));
  EXPECT_NE(error.find("binding strength"), std::string::npos) << error;
  v.binding_strength = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(sim->ApplyVariation(v, &error));
}

}  // namespace
}  // namespace csb
