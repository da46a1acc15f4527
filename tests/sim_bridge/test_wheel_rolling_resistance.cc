// The wheels' rolling resistance: a board coasting on the flat slows by Crr g (corrected for the wheels' own
// rotational inertia), the resisting forces follow the wheels' loads and add up to Crr times the weight with Cassie
// on the board, and a board on a slope gentler than Crr stays put while a steeper one rolls away.
#include "csb/cassie_board_sim/wheel_rolling_resistance.h"

#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "csb/cassie_board_sim/model_variation.h"
#include "csb/mujoco/mujoco_handles.h"

namespace csb {
namespace {

const std::string kBoardScene = std::string(CSB_MODEL_DIR) + "/scene_board.xml";
const std::string kRiderScene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";
constexpr double kGravity = 9.81;
const char* const kWheels[] = {"wheel_back_left", "wheel_back_right", "wheel_front_left", "wheel_front_right"};

// The board alone, loaded from the scene, with the rolling resistance `crr` and the slope (NaN: flat).
struct Board {
  MjModelAndData mj;
  WheelRollingResistance rolling;
  int board_dof = -1, board_qpos = -1;

  bool Load(double crr, double slope, std::string* error) {
    mj = LoadMjModelAndData(kBoardScene, error);
    if (!mj) return false;
    ModelVariation v;
    v.rolling_resistance = crr;
    v.slope = slope;
    if (!ApplyModelVariation(v, mj.model.get(), mj.data.get(), error)) return false;
    if (!rolling.Bind(mj.model.get(), error)) return false;
    const int j = mj_name2id(mj.model.get(), mjOBJ_JOINT, "board");
    board_dof = mj.model->jnt_dofadr[j];
    board_qpos = mj.model->jnt_qposadr[j];
    mj_forward(mj.model.get(), mj.data.get());
    return rolling.bound();
  }
  void Step() {
    mj_step(mj.model.get(), mj.data.get());
    rolling.Update(mj.model.get(), mj.data.get());
  }
  // Board velocity along its heading (world +y in the scene).
  double Speed() const { return mj.data->qvel[board_dof + 1]; }
  double Y() const { return mj.data->qpos[board_qpos + 1]; }
  // The board and its wheels rolling at `speed` along +y (wheel axes along world -x: w = v / r).
  void SetSpeed(double speed) {
    mj.data->qvel[board_dof + 1] = speed;
    for (const char* name : kWheels) {
      const int j = mj_name2id(mj.model.get(), mjOBJ_JOINT, name);
      const int g = mj_name2id(mj.model.get(), mjOBJ_GEOM, name);
      mj.data->qvel[mj.model->jnt_dofadr[j]] = -speed / mj.model->geom_size[3 * g];
    }
    mj_forward(mj.model.get(), mj.data.get());
  }
  double Mass() const { return BoardMass(mj.model.get()); }
  // Mass plus the wheels' spin inertia seen at the ground: what the resisting force decelerates.
  double EffectiveMass() const {
    double m = Mass();
    for (const char* name : kWheels) {
      const int g = mj_name2id(mj.model.get(), mjOBJ_GEOM, name);
      const int b = mj.model->geom_bodyid[g];
      const double r = mj.model->geom_size[3 * g];
      m += mj.model->body_inertia[3 * b + 1] / (r * r);  // axle along the body's y
    }
    return m;
  }
};

// Mean deceleration over `seconds` of coasting from `v0` (after 0.2 s to settle onto the ground).
double CoastDeceleration(double crr, double v0, double seconds) {
  Board b;
  std::string error;
  EXPECT_TRUE(b.Load(crr, std::nan(""), &error)) << error;
  for (int k = 0; k < 400; ++k) b.Step();
  b.SetSpeed(v0);
  for (int k = 0; k < 20; ++k) b.Step();
  const double t0 = b.mj.data->time, s0 = b.Speed();
  while (b.mj.data->time < t0 + seconds) b.Step();
  return (s0 - b.Speed()) / (b.mj.data->time - t0);
}

TEST(WheelRollingResistance, CoastingBoardSlowsByCrrTimesGravity) {
  Board b;
  std::string error;
  ASSERT_TRUE(b.Load(0.005, std::nan(""), &error)) << error;
  const double lossless = CoastDeceleration(0.0, 1.0, 3.0);  // the bearings' and pivots' own share
  EXPECT_GE(lossless, 0.0);
  for (double crr : {0.005, 0.01}) {
    const double expected = crr * kGravity * b.Mass() / b.EffectiveMass();
    const double measured = CoastDeceleration(crr, 1.0, 3.0) - lossless;
    EXPECT_NEAR(measured, expected, 0.05 * expected) << "Crr " << crr;
  }
}

TEST(WheelRollingResistance, SceneDefaultIsUrethaneOnASmoothFloor) {
  std::string error;
  MjModelAndData mj = LoadMjModelAndData(kRiderScene, &error);
  ASSERT_TRUE(mj) << error;
  EXPECT_DOUBLE_EQ(SceneRollingResistance(mj.model.get()), 0.005);  // models/snakeboard.xml
}

TEST(WheelRollingResistance, ForcesSumToCrrTimesTheWeightOfABoardAtRest) {
  Board b;
  std::string error;
  ASSERT_TRUE(b.Load(0.008, std::nan(""), &error)) << error;
  for (int k = 0; k < 1000; ++k) b.Step();  // 0.5 s: settled on its wheels
  double total = 0;
  for (double f : b.rolling.ResistingForces(b.mj.model.get())) {
    EXPECT_GT(f, 0.0);
    total += f;
  }
  EXPECT_NEAR(total, 0.008 * b.Mass() * kGravity, 0.01 * 0.008 * b.Mass() * kGravity);
}

// With Cassie on the board each wheel resists with Crr times its own load (the normal forces of its contacts),
// whatever the loads are: here the robot, unpowered, is still settling onto the pads.
TEST(WheelRollingResistance, EachWheelResistsWithCrrTimesItsOwnLoad) {
  std::string error;
  auto sim = CassieBoardSim::Load(kRiderScene, &error);
  ASSERT_TRUE(sim) << error;
  ModelVariation v;
  v.rolling_resistance = 0.008;
  ASSERT_TRUE(sim->ApplyVariation(v, &error)) << error;
  ASSERT_TRUE(sim->ResetToStandingPose(&error)) << error;
  const mjModel* m = sim->model();
  for (int k = 0; k < 100; ++k) {
    sim->Step();
    if (k % 10 != 9) continue;
    // The loads of the solve the forces were set from: mj_step1 has since found new contacts but not solved them.
    std::array<double, WheelRollingResistance::kNumWheels> load{};
    const mjData* d = sim->data();
    for (int c = 0; c < d->ncon; ++c)
      for (int w = 0; w < 4; ++w) {
        const int g = mj_name2id(m, mjOBJ_GEOM, kWheels[w]);
        if (d->contact[c].geom1 != g && d->contact[c].geom2 != g) continue;
        mjtNum f[6];
        mj_contactForce(m, d, c, f);
        load[w] += f[0];
      }
    const auto forces = sim->RollingResistanceForces();
    for (int w = 0; w < 4; ++w) EXPECT_GT(forces[w], 0.0) << kWheels[w];
    double total_load = 0, total_force = 0;
    for (int w = 0; w < 4; ++w) total_load += load[w], total_force += forces[w];
    // Within a step's change of the loads while the robot settles.
    EXPECT_NEAR(total_force, 0.008 * total_load, 0.1 * 0.008 * total_load) << "step " << k;
  }
  // Lossless: nothing resists.
  auto lossless = CassieBoardSim::Load(kRiderScene, &error);
  ASSERT_TRUE(lossless) << error;
  v.rolling_resistance = 0.0;
  ASSERT_TRUE(lossless->ApplyVariation(v, &error)) << error;
  ASSERT_TRUE(lossless->ResetToStandingPose(&error)) << error;
  lossless->Step();
  for (double f : lossless->RollingResistanceForces()) EXPECT_EQ(f, 0.0);
}

// Distance rolled in 3 s from rest on the slope, m.
double RolledOnSlope(double crr, double slope) {
  Board b;
  std::string error;
  EXPECT_TRUE(b.Load(crr, slope, &error)) << error;
  for (int k = 0; k < 400; ++k) b.Step();
  const double y0 = b.Y();
  for (int k = 0; k < 6000; ++k) b.Step();
  return std::fabs(b.Y() - y0);
}

TEST(WheelRollingResistance, HoldsOnASlopeGentlerThanCrrAndRollsOnASteeperOne) {
  EXPECT_LT(RolledOnSlope(0.005, 0.003), 0.002);
  EXPECT_GT(RolledOnSlope(0.002, 0.003), 0.02);  // 0.5 g (0.003 - 0.002) t^2 is 0.04 m less the bearings
}

TEST(WheelRollingResistance, OutOfRangeCoefficientIsRefused) {
  std::string error;
  MjModelAndData mj = LoadMjModelAndData(kBoardScene, &error);
  ASSERT_TRUE(mj) << error;
  for (double crr : {-0.001, 0.2, std::nan("1")}) {
    ModelVariation v;
    v.rolling_resistance = crr;
    error.clear();
    if (std::isnan(crr)) {
      EXPECT_TRUE(ApplyModelVariation(v, mj.model.get(), mj.data.get(), &error));  // NaN: as in the scene
      continue;
    }
    EXPECT_FALSE(ApplyModelVariation(v, mj.model.get(), mj.data.get(), &error)) << crr;
    EXPECT_NE(error.find("rolling resistance"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace csb
