// The achilles loop relation and the raw-output mapping, on their own and against the full closed-chain model
// models/cassie.xml (skipped when that file is absent).
#include "csb/cassie_model/achilles_loop.h"

#include <filesystem>
#include <limits>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include "csb/cassie_model/cassie_kinematics.h"
#include "csb/cassie_model/raw_output_mapping.h"
#include "test_helpers.h"

namespace csb::cassie_model {
namespace {

using testing::ReducedModel;

TEST(AchillesLoopTest, NominalStandingPoseClosesTheLoop) {
  // The public nominal pose: knee -1.1997, shin 0 -> tarsus 1.4267 (4 digits).
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const LoopClosure tarsus = SolveTarsusFromAchilles(ReducedModel(), leg, -1.1997, 0.0);
    ASSERT_TRUE(tarsus.closed);
    EXPECT_NEAR(tarsus.angle, 1.4267, 1e-4);
  }
}

TEST(AchillesLoopTest, SolvedTarsusClosesTheRodAndHeelSolveInvertsIt) {
  const CassieModel& model = ReducedModel();
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> knee(-2.4, -0.8), shin(-0.1, 0.1), heel(-0.1, 0.1);
  for (int trial = 0; trial < 200; ++trial) {
    const Leg leg = trial % 2 ? Leg::kRight : Leg::kLeft;
    const double k = knee(rng), s = shin(rng), h = heel(rng);
    const LoopClosure tarsus = SolveTarsusFromAchilles(model, leg, k, s, h);
    ASSERT_TRUE(tarsus.closed) << k << " " << s;
    EXPECT_GT(tarsus.angle, model.joint_limit(kLeftTarsus).lower);
    EXPECT_LT(tarsus.angle, model.joint_limit(kLeftTarsus).upper);
    EXPECT_NEAR(AchillesLoopGap(model, leg, k, s, tarsus.angle, h), 0.0, 1e-12);
    const LoopClosure heel_back = SolveHeelSpringFromAchilles(model, leg, k, s, tarsus.angle);
    ASSERT_TRUE(heel_back.closed);
    EXPECT_NEAR(heel_back.angle, h, 1e-9);
  }
}

TEST(AchillesLoopTest, BendingTheKneeMoreRaisesTheTarsusAngle) {
  // The rod is fixed to the thigh: folding the knee (more negative) makes the tarsus fold forward (larger angle).
  const LoopClosure straight = SolveTarsusFromAchilles(ReducedModel(), Leg::kLeft, -1.0, 0.0);
  const LoopClosure bent = SolveTarsusFromAchilles(ReducedModel(), Leg::kLeft, -1.5, 0.0);
  ASSERT_TRUE(straight.closed && bent.closed);
  EXPECT_GT(bent.angle, straight.angle + 0.3);
}

TEST(AchillesLoopTest, ImpossibleMeasurementsAreReportedNotClosed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SolveHeelSpringFromAchilles(ReducedModel(), Leg::kLeft, -1.1997, 0.0, nan).closed);
  EXPECT_FALSE(SolveTarsusFromAchilles(ReducedModel(), Leg::kRight, nan, 0.0).closed);
  // A rod far longer than the leg cannot meet the heel spring at any angle.
  AchillesGeometry long_rod;
  long_rod.rod_length = 2.0;
  EXPECT_FALSE(SolveTarsusFromAchilles(ReducedModel(), Leg::kLeft, -1.1997, 0.0, 0.0, long_rod).closed);
  EXPECT_FALSE(SolveHeelSpringFromAchilles(ReducedModel(), Leg::kLeft, -1.1997, 0.0, 1.4267, long_rod).closed);
}

TEST(RawOutputMappingTest, DrivesAndEncodersLandOnTheirJoints) {
  RawJointMeasurements raw;
  for (int m = 0; m < kNumMotors; ++m) {
    raw.motor_position[m] = 0.01 * (m + 1);
    raw.motor_velocity[m] = -0.1 * (m + 1);
  }
  const double knee = -1.1997;
  raw.motor_position[kLeftKneeMotor] = knee;
  raw.motor_position[kRightKneeMotor] = knee;
  const double tarsus = SolveTarsusFromAchilles(ReducedModel(), Leg::kLeft, knee, 0.02, 0.03).angle;
  raw.encoder_position = {0.02, tarsus, -1.6, 0.02, tarsus, -1.5};
  raw.encoder_velocity = {0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  ReducedJointState out;
  MapRawToReduced(ReducedModel(), raw, &out);
  EXPECT_EQ(out.position[kLeftHipRoll], raw.motor_position[kLeftHipRollMotor]);
  EXPECT_EQ(out.velocity[kRightHipPitch], raw.motor_velocity[kRightHipPitchMotor]);
  EXPECT_EQ(out.position[kLeftShin], 0.02);
  EXPECT_EQ(out.velocity[kLeftTarsus], 0.6);
  EXPECT_EQ(out.position[kRightToe], -1.5);
  EXPECT_EQ(out.velocity[kRightToe], 1.0);
  ASSERT_TRUE(out.achilles_loop_closed[0]);
  EXPECT_NEAR(out.heel_spring_deflection[0], 0.03, 1e-9);
  // The right leg is the mirror image: the same angles close its loop with the same heel deflection.
  EXPECT_NEAR(out.heel_spring_deflection[1], 0.03, 1e-9);
}

// --- Against the full closed-chain model ---------------------------------------------------------------------

class FullModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = std::string(CSB_MODEL_DIR) + "/cassie.xml";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    std::string error;
    mj_ = LoadMjModel(path, &error);
    ASSERT_NE(mj_, nullptr) << error;
    data_ = MakeMjData(mj_.get());
  }
  int Id(mjtObj type, const std::string& name) const {
    const int id = mj_name2id(mj_.get(), type, name.c_str());
    EXPECT_GE(id, 0) << name;
    return id;
  }
  double& Qpos(const std::string& joint) { return data_->qpos[mj_->jnt_qposadr[Id(mjOBJ_JOINT, joint)]]; }
  Eigen::Vector3d BodyPoint(const std::string& body, const Eigen::Vector3d& local) const {
    const int id = Id(mjOBJ_BODY, body);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(data_->xmat + 9 * id);
    return Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * id) + rotation * local;
  }

  MjModelPtr mj_;
  MjDataPtr data_;
};

TEST_F(FullModelTest, TotalMassIsConservedByTheLumping) {
  EXPECT_NEAR(ReducedModel().total_mass(), mj_getTotalmass(mj_.get()), 1e-9);
}

TEST_F(FullModelTest, FeetAndImuAgreeWithTheReducedKinematics) {
  // The foot hangs from the tarsus in both models, so with the 14 joints equal the contact points must coincide.
  const CassieModel& model = ReducedModel();
  testing::RandomState random(41);
  CassieKinematics kin;
  double error = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const ConfigVector q = random.Config(model);
    UpdateKinematics(model, q, VelocityVector::Zero(), &kin);
    mj_resetData(mj_.get(), data_.get());
    for (int i = 0; i < 7; ++i) data_->qpos[i] = q[i];
    for (int j = 0; j < kNumLegJoints; ++j) Qpos(std::string(kJointNames[j])) = q[7 + j];
    mj_kinematics(mj_.get(), data_.get());
    for (int p = 0; p < kNumContactPoints; ++p) {
      const int site = Id(mjOBJ_SITE, std::string(kContactPointNames[p]));
      error = std::max(error, (kin.contact_position[p] - Eigen::Map<Eigen::Vector3d>(data_->site_xpos + 3 * site))
                                  .cwiseAbs()
                                  .maxCoeff());
    }
    const int imu = Id(mjOBJ_SITE, "imu");
    error = std::max(error, (kin.link_position[model.imu_link()] - Eigen::Map<Eigen::Vector3d>(data_->site_xpos + 3 * imu))
                                .cwiseAbs()
                                .maxCoeff());
  }
  EXPECT_LT(error, 1e-9);
}

TEST_F(FullModelTest, SolvedTarsusPutsTheHeelAnchorAtRodLengthFromTheThighAnchor) {
  const CassieModel& model = ReducedModel();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> knee(-2.4, -0.8), shin(-0.1, 0.1), heel(-0.1, 0.1);
  const Eigen::Vector3d heel_anchor(kHeelSpringAnchor[0], kHeelSpringAnchor[1], kHeelSpringAnchor[2]);
  for (int trial = 0; trial < 100; ++trial) {
    const Leg leg = trial % 2 ? Leg::kRight : Leg::kLeft;
    const std::string side = leg == Leg::kLeft ? "left" : "right";
    const double k = knee(rng), s = shin(rng), h = heel(rng);
    const LoopClosure tarsus = SolveTarsusFromAchilles(model, leg, k, s, h);
    ASSERT_TRUE(tarsus.closed);
    mj_resetData(mj_.get(), data_.get());
    Qpos(side + "_knee") = k;
    Qpos(side + "_shin") = s;
    Qpos(side + "_tarsus") = tarsus.angle;
    Qpos(side + "_heel_spring") = h;
    mj_kinematics(mj_.get(), data_.get());
    const Eigen::Vector3d rod_base = BodyPoint(side + "_achilles_rod", Eigen::Vector3d::Zero());
    const Eigen::Vector3d heel_point = BodyPoint(side + "_heel_spring", heel_anchor);
    EXPECT_NEAR((heel_point - rod_base).norm(), kAchillesRodLength, 1e-9) << side << " knee " << k;
  }
}

TEST_F(FullModelTest, SimulatedClosedChainSettlesOnTheSolvedTarsus) {
  // Weightless robot, knees moved away from the reference pose: the connect constraints pull the tarsus and heel
  // spring into the closed loop. The simulated tarsus must then be what the relation predicts from the simulated
  // knee, shin and heel spring, given the loop geometry of the full model: a MuJoCo <connect> meets the heel spring
  // where the rod's tip is in the reference pose, which with the 5-digit public rod frame is 2.2 mm from the robot's
  // heel-spring anchor (0.11877, -0.01, 0). With the robot's anchor the tarsus differs by a few mrad.
  const int left_loop = Id(mjOBJ_EQUALITY, "left_achilles_loop");
  AchillesGeometry full_model_geometry;
  full_model_geometry.heel_anchor = Eigen::Map<const Eigen::Vector3d>(mj_->eq_data + mjNEQDATA * left_loop + 3);
  // No gravity and extra joint damping so the robot comes to rest and the soft constraints carry no load.
  mj_->opt.gravity[2] = 0;
  for (int i = 0; i < mj_->nv; ++i) mj_->dof_damping[i] += 2.0;
  mj_resetData(mj_.get(), data_.get());
  Qpos("left_knee") = -1.25;
  Qpos("right_knee") = -0.95;
  for (int step = 0; step < 4000; ++step) mj_step(mj_.get(), data_.get());
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const std::string side = leg == Leg::kLeft ? "left" : "right";
    const double knee = Qpos(side + "_knee"), shin = Qpos(side + "_shin"), heel = Qpos(side + "_heel_spring");
    const LoopClosure same_geometry = SolveTarsusFromAchilles(ReducedModel(), leg, knee, shin, heel, full_model_geometry);
    const LoopClosure robot_geometry = SolveTarsusFromAchilles(ReducedModel(), leg, knee, shin, heel);
    ASSERT_TRUE(same_geometry.closed && robot_geometry.closed);
    // MuJoCo's connect is soft (solref 0.005): a residual of ~2e-5 m at the heel (0.12 m lever) is ~2e-4 rad.
    EXPECT_NEAR(Qpos(side + "_tarsus"), same_geometry.angle, 5e-4) << side;
    EXPECT_NEAR(Qpos(side + "_tarsus"), robot_geometry.angle, 5e-3) << side;
    const Eigen::Vector3d rod_tip = BodyPoint(side + "_achilles_rod", Eigen::Vector3d(kAchillesRodLength, 0, 0));
    Eigen::Vector3d anchor = full_model_geometry.heel_anchor;
    if (leg == Leg::kRight) anchor.z() = -anchor.z();
    const Eigen::Vector3d heel_point = BodyPoint(side + "_heel_spring", anchor);
    std::printf("%s: connect residual %.3g m, |qvel| %.3g\n", side.c_str(), (rod_tip - heel_point).norm(),
                Eigen::Map<Eigen::VectorXd>(data_->qvel, mj_->nv).norm());
    std::printf("%s: knee %.4f shin %.5f heel %.5f: simulated tarsus %.6f, loop with the full model's anchor %.6f, "
                "with the robot's anchor %.6f\n",
                side.c_str(), knee, shin, heel, Qpos(side + "_tarsus"), same_geometry.angle, robot_geometry.angle);
  }
}

}  // namespace
}  // namespace csb::cassie_model
