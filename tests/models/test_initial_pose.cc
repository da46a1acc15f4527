// SolveStandingPose on the three scenes: loops closed, feet flat on the pads, board on its wheels; then Cassie,
// held by a joint PD on its motors, stays standing on the passive board.
#include "csb/cassie_board_sim/initial_pose.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "csb/cassie_joints.h"
#include "model_fixture.h"

namespace csb::test {
namespace {

constexpr double kTolerance = 1e-4;  // m

// Largest violation of the equality constraints as MuJoCo itself computes it (efc_pos of the equality rows), and
// how many such rows there are.
double MaxEqualityViolation(const mjData* d, int* rows) {
  double worst = 0;
  *rows = 0;
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_type[i] != mjCNSTR_EQUALITY) continue;
    ++*rows;
    worst = std::fmax(worst, std::fabs(d->efc_pos[i]));
  }
  return worst;
}

// Signed distance from a sphere geom's surface to a box geom's top face.
double GapToTop(const mjModel* m, const mjData* d, int sphere, int box) {
  const mjtNum* r = d->geom_xmat + 9 * box;
  const mjtNum normal[3] = {r[2], r[5], r[8]};
  mjtNum rel[3];
  mju_sub3(rel, d->geom_xpos + 3 * sphere, d->geom_xpos + 3 * box);
  return mju_dot3(rel, normal) - m->geom_size[3 * box + 2] - m->geom_size[3 * sphere];
}

// Foot point position in the pad top's own x-y frame, relative to the pad centre.
void InPadFrame(const mjData* d, int sphere, int box, double* x, double* y) {
  const mjtNum* r = d->geom_xmat + 9 * box;
  mjtNum rel[3];
  mju_sub3(rel, d->geom_xpos + 3 * sphere, d->geom_xpos + 3 * box);
  *x = rel[0] * r[0] + rel[1] * r[3] + rel[2] * r[6];
  *y = rel[0] * r[1] + rel[1] * r[4] + rel[2] * r[7];
}

class StandingPoseTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    std::string error;
    m_ = LoadModel(GetParam(), &error);
    ASSERT_TRUE(m_) << error;
    d_.reset(mj_makeData(m_.get()));
  }
  int Geom(const char* name) const { return Id(m_.get(), mjOBJ_GEOM, name); }

  ModelPtr m_;
  DataPtr d_;
};

TEST_P(StandingPoseTest, ClosesLoopsAndPutsFeetFlatOnThePads) {
  const InitialPoseResult result = SolveStandingPose(m_.get(), d_.get());
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_LT(result.max_loop_residual_m, kTolerance);
  EXPECT_LT(result.max_foot_height_error_m, kTolerance);

  mj_forward(m_.get(), d_.get());
  int rows = 0;
  EXPECT_LT(MaxEqualityViolation(d_.get(), &rows), kTolerance);
  EXPECT_EQ(rows, 12);  // four connect constraints, three rows each
  const std::array<const char*, kNumContactPoints> spheres = {"left_toe_contact", "left_heel_contact",
                                                              "right_toe_contact", "right_heel_contact"};
  const std::array<const char*, kNumContactPoints> pads = {"pad_front_top", "pad_front_top", "pad_back_top",
                                                           "pad_back_top"};
  for (int i = 0; i < kNumContactPoints; ++i) {
    SCOPED_TRACE(spheres[i]);
    const int sphere = Geom(spheres[i]), pad = Geom(pads[i]);
    EXPECT_NEAR(GapToTop(m_.get(), d_.get(), sphere, pad), 0.0, kTolerance);
    double x, y;
    InPadFrame(d_.get(), sphere, pad, &x, &y);  // inside the pad's top face
    EXPECT_LT(std::fabs(x), m_->geom_size[3 * pad]);
    EXPECT_LT(std::fabs(y), m_->geom_size[3 * pad + 1]);
  }
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    EXPECT_NEAR(d_->qpos[m_->jnt_qposadr[Id(m_.get(), mjOBJ_JOINT, s + "_shin")]], 0.0, 1e-12) << side;
    EXPECT_NEAR(d_->qpos[m_->jnt_qposadr[Id(m_.get(), mjOBJ_JOINT, s + "_heel_spring")]], 0.0, 1e-12) << side;
  }
}

TEST_P(StandingPoseTest, BoardRestsOnAllFourWheels) {
  ASSERT_TRUE(SolveStandingPose(m_.get(), d_.get()).ok);
  const int ground = Geom("ground");
  const mjtNum* r = d_->geom_xmat + 9 * ground;
  const mjtNum normal[3] = {r[2], r[5], r[8]};
  for (const char* w : {"wheel_back_left", "wheel_back_right", "wheel_front_left", "wheel_front_right"}) {
    mjtNum rel[3];
    mju_sub3(rel, d_->geom_xpos + 3 * Geom(w), d_->geom_xpos + 3 * ground);
    EXPECT_NEAR(mju_dot3(rel, normal) - m_->geom_size[3 * Geom(w)], 0.0, 1e-9) << w;
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, StandingPoseTest,
                         ::testing::Values("scene_flat.xml", "scene_incline.xml", "scene_obstacles.xml"));

TEST(StandingPoseErrors, ModelWithoutBoardOrKeyframeIsRefused) {
  std::string error;
  ModelPtr m = LoadModel("cassie.xml", &error);
  ASSERT_TRUE(m) << error;
  DataPtr d(mj_makeData(m.get()));
  const InitialPoseResult result = SolveStandingPose(m.get(), d.get());
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("stand"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("board"), std::string::npos) << result.error;
}

// Joint PD on the ten motors around the solved standing pose, applied by the test between mj_step calls. A fixed
// joint target alone does not hold Cassie up: under its weight the shin and heel springs deflect by about 0.04 rad
// and lean the whole robot forward until the centre of mass passes the toes; sideways, the line feet roll freely
// about their length and the springs alone are too soft to keep the robot upright over the rolling board. So the
// hold adds two centre-of-mass terms, both on the offset of the centre of mass from the middle of the four contact
// points relative to its value in the solved pose: an ankle torque on both foot motors (fore-aft, robot x) and a
// differential knee torque (sideways, robot y).
class PdHold {
 public:
  PdHold(const mjModel* m, const mjData* d) : pelvis_(mj_name2id(m, mjOBJ_BODY, "pelvis")) {
    for (int k = 0; k < kNumMotors; ++k) {
      const int joint = m->actuator_trnid[2 * k];
      qadr_[k] = m->jnt_qposadr[joint];
      dadr_[k] = m->jnt_dofadr[joint];
      target_[k] = d->qpos[qadr_[k]];
    }
    for (int i = 0; i < kNumContactPoints; ++i) {
      contact_site_[i] = mj_name2id(m, mjOBJ_SITE, std::string(kContactPointNames[i]).c_str());
    }
    previous_com_x_ = d->subtree_com[3 * pelvis_];
    previous_com_y_ = d->subtree_com[3 * pelvis_ + 1];
    com_offset_target_ = previous_com_x_ - Support(d, 0);
    com_offset_target_y_ = previous_com_y_ - Support(d, 1);
  }

  void Apply(const mjModel* m, mjData* d) {
    // Per leg: hip roll, hip yaw, hip pitch, knee, foot.
    static constexpr std::array<double, kMotorsPerLeg> kKp = {400, 400, 1500, 1500, 300};
    static constexpr std::array<double, kMotorsPerLeg> kKd = {8, 8, 20, 20, 5};
    constexpr double kAnkleKp = 800;  // N m per m of centre-of-mass offset
    constexpr double kAnkleKd = 80;   // N m per m/s
    constexpr double kLateralKp = 1000;  // N m per m: differential knee torque, lengthens the leg on the lean side
    constexpr double kLateralKd = 100;   // N m per m/s
    for (int k = 0; k < kNumMotors; ++k) {
      const int j = k % kMotorsPerLeg;
      d->ctrl[k] = kKp[j] * (target_[k] - d->qpos[qadr_[k]]) - kKd[j] * d->qvel[dadr_[k]];
    }
    const double com_x = d->subtree_com[3 * pelvis_];
    const double com_vx = (com_x - previous_com_x_) / m->opt.timestep;
    previous_com_x_ = com_x;
    const double ankle = -kAnkleKp * (com_x - Support(d, 0) - com_offset_target_) - kAnkleKd * com_vx;
    d->ctrl[kLeftFootMotor] += ankle;
    d->ctrl[kRightFootMotor] += ankle;
    const double com_y = d->subtree_com[3 * pelvis_ + 1];
    const double com_vy = (com_y - previous_com_y_) / m->opt.timestep;
    previous_com_y_ = com_y;
    const double lateral = kLateralKp * (com_y - Support(d, 1) - com_offset_target_y_) + kLateralKd * com_vy;
    d->ctrl[kLeftKneeMotor] += lateral;
    d->ctrl[kRightKneeMotor] -= lateral;
  }

 private:
  double Support(const mjData* d, int axis) const {
    double x = 0;
    for (int site : contact_site_) x += d->site_xpos[3 * site + axis] / kNumContactPoints;
    return x;
  }

  int pelvis_;
  std::array<int, kNumMotors> qadr_{}, dadr_{};
  std::array<double, kNumMotors> target_{};
  std::array<int, kNumContactPoints> contact_site_{};
  double previous_com_x_ = 0;
  double previous_com_y_ = 0;
  double com_offset_target_y_ = 0;
  double com_offset_target_ = 0;  // the standing pose's own offset: no push at the start
};

TEST(PassiveStanding, PdHeldCassieStaysUpOnTheBoard) {
  std::string error;
  ModelPtr m = LoadModel("scene_flat.xml", &error);
  ASSERT_TRUE(m) << error;
  DataPtr d(mj_makeData(m.get()));
  ASSERT_TRUE(SolveStandingPose(m.get(), d.get()).ok);
  const int pelvis = Id(m.get(), mjOBJ_BODY, "pelvis");
  const double start_height = d->xpos[3 * pelvis + 2];
  PdHold hold(m.get(), d.get());

  // The pose starts with the springs at rest: in the first half second they take Cassie's weight (about 4 cm of
  // sag plus the overshoot); from then on the pelvis must hold its height for 2 s.
  const int loaded = static_cast<int>(std::lround(0.5 / m->opt.timestep));
  const int held = loaded + static_cast<int>(std::lround(2.0 / m->opt.timestep));
  const int total = static_cast<int>(std::lround(10.0 / m->opt.timestep));
  double lowest = start_height, loaded_height = start_height, min_held = 1e9, max_held = -1e9;
  for (int i = 0; i < total; ++i) {
    hold.Apply(m.get(), d.get());
    mj_step(m.get(), d.get());
    const double z = d->xpos[3 * pelvis + 2];
    if (i < held) lowest = std::fmin(lowest, z);
    if (i == loaded) loaded_height = z;
    if (i >= loaded && i < held) {
      min_held = std::fmin(min_held, z);
      max_held = std::fmax(max_held, z);
    }
  }
  EXPECT_GT(lowest, start_height - 0.07);
  EXPECT_NEAR(min_held, loaded_height, 0.05);
  EXPECT_NEAR(max_held, loaded_height, 0.05);
  // Ten seconds of contact-rich simulation at 0.5 ms: no MuJoCo warning (instability, bad qacc, contact overflow).
  EXPECT_EQ(WarningCount(d.get()), 0);
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << i;
}

}  // namespace
}  // namespace csb::test
