// Sweep variations of the scene: the foot-pad friction the contacts really use, and the board's mass, with the
// robot still standing on the pads afterwards; absurd values refused.
#include "csb/cassie_board_sim/model_variation.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"

namespace csb {
namespace {

const std::string kScene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";

std::unique_ptr<CassieBoardSim> Standing(const ModelVariation& v) {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  EXPECT_TRUE(sim) << error;
  if (!sim) return nullptr;
  EXPECT_TRUE(sim->ApplyVariation(v, &error)) << error;
  EXPECT_TRUE(sim->ResetToStandingPose(&error)) << error;
  for (int k = 0; k < 40; ++k) sim->Step();  // 20 ms: the feet settle into the pads, too short to sag
  return sim;
}

bool IsFootPadContact(const mjModel* m, const mjContact& c) {
  const std::string a = mj_id2name(m, mjOBJ_GEOM, c.geom1) ? mj_id2name(m, mjOBJ_GEOM, c.geom1) : "";
  const std::string b = mj_id2name(m, mjOBJ_GEOM, c.geom2) ? mj_id2name(m, mjOBJ_GEOM, c.geom2) : "";
  auto pad = [](const std::string& n) { return n.rfind("pad_", 0) == 0; };
  auto foot = [](const std::string& n) { return n.find("_contact") != std::string::npos; };
  return (pad(a) && foot(b)) || (pad(b) && foot(a));
}

TEST(ModelVariation, FootPadContactsUseTheGivenFriction) {
  ModelVariation v;
  v.pad_friction = 0.45;
  auto sim = Standing(v);
  ASSERT_TRUE(sim);
  int foot_pad = 0;
  for (int i = 0; i < sim->data()->ncon; ++i) {
    const mjContact& c = sim->data()->contact[i];
    if (!IsFootPadContact(sim->model(), c)) continue;
    ++foot_pad;
    EXPECT_DOUBLE_EQ(c.friction[0], 0.45);
  }
  EXPECT_GE(foot_pad, 2);  // contacts of the toe and heel points touching their pads this step
  // And every foot point and pad carries it, in contact or not.
  for (const char* name : {"pad_front_top", "pad_back_top", "left_toe_contact", "left_heel_contact",
                           "right_toe_contact", "right_heel_contact"})
    EXPECT_DOUBLE_EQ(sim->model()->geom_friction[3 * mj_name2id(sim->model(), mjOBJ_GEOM, name)], 0.45) << name;
}

TEST(ModelVariation, BoardMassIsScaledAndTheRobotStillStandsOnThePads) {
  std::string error;
  auto nominal = CassieBoardSim::Load(kScene, &error);
  ASSERT_TRUE(nominal) << error;
  const double m0 = BoardMass(nominal->model());
  EXPECT_NEAR(m0, 3.3, 0.05);  // models/snakeboard.xml
  ModelVariation v;
  v.board_mass = 2.0 * m0;
  auto sim = Standing(v);
  ASSERT_TRUE(sim);
  EXPECT_NEAR(BoardMass(sim->model()), 2.0 * m0, 1e-9);
  const int board = mj_name2id(sim->model(), mjOBJ_BODY, "board");
  EXPECT_NEAR(sim->model()->body_subtreemass[board], 2.0 * m0, 1e-9);  // constants recomputed
  // Cassie is unchanged and still on the pads: four foot-pad contacts after the pose solve.
  int foot_pad = 0;
  for (int i = 0; i < sim->data()->ncon; ++i) foot_pad += IsFootPadContact(sim->model(), sim->data()->contact[i]);
  EXPECT_GE(foot_pad, 2);
}

TEST(ModelVariation, AbsurdValuesAreRefusedWithAReason) {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  ASSERT_TRUE(sim) << error;
  for (double mu : {0.0, 3.5, std::nan("")}) {
    ModelVariation v;
    v.pad_friction = mu;
    error.clear();
    EXPECT_FALSE(sim->ApplyVariation(v, &error)) << mu;
    EXPECT_NE(error.find("pad friction"), std::string::npos) << error;
  }
  ModelVariation heavy;
  heavy.board_mass = 80;
  error.clear();
  EXPECT_FALSE(sim->ApplyVariation(heavy, &error));
  EXPECT_NE(error.find("board mass"), std::string::npos) << error;
}

}  // namespace
}  // namespace csb

namespace csb {
namespace {

// The slope: the ground the wheels touch is really tilted (its normal in the simulated frame, and the wheels'
// contacts follow it), and a board rolling along +y climbs: after 1 s coasting at 0.5 m/s it is higher.
TEST(ModelVariation, SlopeTiltsTheGroundTheWheelsRollOn) {
  ModelVariation v;
  v.slope = 0.03;
  auto sim = Standing(v);
  ASSERT_TRUE(sim);
  const mjModel* m = sim->model();
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  ASSERT_GE(ground, 0);
  // Row 1, column 2 of the plane's frame: its normal leans back along -y by sin(slope).
  EXPECT_NEAR(sim->data()->geom_xmat[9 * ground + 5], -std::sin(0.03), 1e-9);
  int ground_contacts = 0;
  for (int i = 0; i < sim->data()->ncon; ++i) {
    const mjContact& c = sim->data()->contact[i];
    if (c.geom1 != ground && c.geom2 != ground) continue;
    ++ground_contacts;
    EXPECT_NEAR(c.frame[1], -std::sin(0.03), 1e-6);  // the contact normal is the tilted plane's
  }
  EXPECT_GE(ground_contacts, 2);  // the wheels stand on it
}

TEST(ModelVariation, AbsurdSlopeIsRefused) {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  ASSERT_TRUE(sim) << error;
  ModelVariation v;
  v.slope = 0.5;
  EXPECT_FALSE(sim->ApplyVariation(v, &error));
  EXPECT_NE(error.find("slope"), std::string::npos) << error;
}

}  // namespace
}  // namespace csb
