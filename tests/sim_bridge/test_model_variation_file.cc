// The variations a deployment does not know: drawn reproducibly inside their documented ranges, written to and read
// from a small YAML file, applied to the scene (masses, the pelvis' centre of mass, motor torques, pads, springs)
// with the robot still standing, the sensor errors added by the sensor model, and bad files refused by key.
#include "csb/cassie_board_sim/model_variation_file.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <csb/config_error.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"
#include "sensor_model.h"

namespace csb {
namespace {

const std::string kScene = std::string(CSB_MODEL_DIR) + "/scene_flat.xml";

std::unique_ptr<CassieBoardSim> Load() {
  std::string error;
  auto sim = CassieBoardSim::Load(kScene, &error);
  EXPECT_TRUE(sim) << error;
  return sim;
}

TEST(ModelVariationDraw, SameSeedSameVariationOtherSeedOther) {
  auto sim = Load();
  ASSERT_TRUE(sim);
  const std::string a = ModelVariationYaml(DrawModelVariation(sim->model(), 7), 7);
  EXPECT_EQ(a, ModelVariationYaml(DrawModelVariation(sim->model(), 7), 7));
  EXPECT_NE(a, ModelVariationYaml(DrawModelVariation(sim->model(), 8), 8));
}

TEST(ModelVariationDraw, EveryValueInsideItsCampaignRange) {
  auto sim = Load();
  ASSERT_TRUE(sim);
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const ModelVariation v = DrawModelVariation(sim->model(), seed);
    // Every robot body with mass: pelvis and both legs (the board's bodies are not the robot's).
    EXPECT_GE(v.body_mass_scale.size(), 20u);
    for (const auto& [name, s] : v.body_mass_scale) {
      EXPECT_NE(name.rfind("pad", 0), 0u) << name;
      EXPECT_NE(name.rfind("wheel", 0), 0u) << name;
      EXPECT_GE(s, 0.9) << name;
      EXPECT_LE(s, 1.1) << name;
    }
    for (double o : v.pelvis_com_offset) EXPECT_LE(std::fabs(o), 0.02);
    for (double s : v.motor_torque_scale) EXPECT_TRUE(s >= 0.9 && s <= 1.1) << s;
    EXPECT_TRUE(v.joint_damping_scale >= 0.5 && v.joint_damping_scale <= 2.0) << v.joint_damping_scale;
    EXPECT_TRUE(v.joint_friction_scale >= 0.5 && v.joint_friction_scale <= 2.0) << v.joint_friction_scale;
    EXPECT_TRUE(v.spring_stiffness_scale >= 0.85 && v.spring_stiffness_scale <= 1.15);
    EXPECT_TRUE(v.pad_friction >= 0.5 && v.pad_friction <= 1.2) << v.pad_friction;
    EXPECT_TRUE(v.board_mass >= 2.0 && v.board_mass <= 5.0) << v.board_mass;
    EXPECT_LE(std::fabs(v.pad_offset), 0.005);
    EXPECT_TRUE(v.rolling_resistance >= 0.002 && v.rolling_resistance <= 0.01) << v.rolling_resistance;
    for (double b : v.gyro_bias) EXPECT_LE(std::fabs(b), 0.5 * M_PI / 180);
    for (double o : v.motor_encoder_offset) EXPECT_LE(std::fabs(o), 0.1 * M_PI / 180);
    for (double o : v.joint_encoder_offset) EXPECT_LE(std::fabs(o), 0.1 * M_PI / 180);
    EXPECT_TRUE(v.transport_delay_s >= 0 && v.transport_delay_s <= 0.002);
  }
}

TEST(ModelVariationFile, RoundTripKeepsEveryValue) {
  auto sim = Load();
  ASSERT_TRUE(sim);
  const ModelVariation v = DrawModelVariation(sim->model(), 3);
  uint64_t seed = 0;
  const ModelVariation back = ParseModelVariation(ModelVariationYaml(v, 3), "draw3.yaml", &seed);
  EXPECT_EQ(seed, 3u);
  ASSERT_EQ(back.body_mass_scale.size(), v.body_mass_scale.size());
  for (size_t i = 0; i < v.body_mass_scale.size(); ++i) {
    EXPECT_EQ(back.body_mass_scale[i].first, v.body_mass_scale[i].first);
    EXPECT_EQ(back.body_mass_scale[i].second, v.body_mass_scale[i].second);
  }
  EXPECT_EQ(back.motor_torque_scale, v.motor_torque_scale);
  EXPECT_EQ(back.pelvis_com_offset, v.pelvis_com_offset);
  EXPECT_EQ(back.gyro_bias, v.gyro_bias);
  EXPECT_EQ(back.joint_encoder_offset, v.joint_encoder_offset);
  EXPECT_EQ(back.pad_friction, v.pad_friction);
  EXPECT_EQ(back.board_mass, v.board_mass);
  EXPECT_EQ(back.rolling_resistance, v.rolling_resistance);
  EXPECT_EQ(back.transport_delay_s, v.transport_delay_s);
  EXPECT_EQ(ModelVariationYaml(back, 3), ModelVariationYaml(v, 3));
}

TEST(ModelVariationFile, KeysLeftOutKeepTheScene) {
  const ModelVariation v = ParseModelVariation("body_mass_scale: {pelvis: 1.2}\n", "pelvis.yaml");
  ASSERT_EQ(v.body_mass_scale.size(), 1u);
  EXPECT_EQ(v.body_mass_scale[0].first, "pelvis");
  EXPECT_DOUBLE_EQ(v.body_mass_scale[0].second, 1.2);
  EXPECT_LT(v.pad_friction, 0);
  EXPECT_LT(v.board_mass, 0);
  EXPECT_TRUE(std::isnan(v.rolling_resistance));
  EXPECT_EQ(v.motor_torque_scale[3], 1.0);
  EXPECT_EQ(v.transport_delay_s, 0.0);
}

void ExpectRefused(const std::string& text, const std::string& key_in_message) {
  try {
    ParseModelVariation(text, "bad.yaml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(key_in_message), std::string::npos) << what;
  }
}

TEST(ModelVariationFile, BadValuesAreRefusedByKey) {
  ExpectRefused("pad_fricton: 0.8\n", "pad_fricton");                       // unknown key
  ExpectRefused("board_mass: 80\n", "board_mass");                          // out of range
  ExpectRefused("board_mass: heavy\n", "board_mass");                       // not a number
  ExpectRefused("motor_torque_scale: [1, 1, 1]\n", "motor_torque_scale");   // wrong length
  ExpectRefused("motor_torque_scale: [1, 1, 1, 1, 1, 1, 1, 1, 1, 3]\n", "motor_torque_scale");
  ExpectRefused("body_mass_scale: {pelvis: 4}\n", "body_mass_scale.pelvis");
  ExpectRefused("transport_delay: 0.5\n", "transport_delay");
  ExpectRefused("gyro_bias: [0.1, 0, 0]\n", "gyro bias");
  ExpectRefused("[1, 2]\n", "map");
}

TEST(ModelVariationApply, ChangesTheSceneAsStated) {
  auto plain = Load();
  auto varied = Load();
  ASSERT_TRUE(plain && varied);
  ModelVariation v;
  v.body_mass_scale = {{"pelvis", 1.2}};
  v.pelvis_com_offset = {0.02, 0.0, 0.0};
  v.motor_torque_scale.fill(0.9);
  v.spring_stiffness_scale = 1.15;
  v.joint_damping_scale = 2.0;
  v.pad_offset = 0.005;
  std::string error;
  ASSERT_TRUE(varied->ApplyVariation(v, &error)) << error;
  const mjModel* a = plain->model();
  const mjModel* b = varied->model();
  const int pelvis = mj_name2id(a, mjOBJ_BODY, "pelvis");
  EXPECT_NEAR(b->body_mass[pelvis], 1.2 * a->body_mass[pelvis], 1e-12);
  EXPECT_NEAR(b->body_ipos[3 * pelvis] - a->body_ipos[3 * pelvis], 0.02, 1e-12);
  const int shin = mj_name2id(a, mjOBJ_JOINT, "left_shin");
  EXPECT_NEAR(b->jnt_stiffness[shin], 1.15 * 1500, 1e-9);
  const int knee = mj_name2id(a, mjOBJ_JOINT, "left_knee");
  EXPECT_NEAR(b->dof_damping[a->jnt_dofadr[knee]], 2.0 * a->dof_damping[a->jnt_dofadr[knee]], 1e-12);
  const int back = mj_name2id(a, mjOBJ_BODY, "pad_back"), front = mj_name2id(a, mjOBJ_BODY, "pad_front");
  EXPECT_NEAR(b->body_pos[3 * front] - b->body_pos[3 * back], 0.27 + 0.01, 1e-12);  // l = 0.135 + 0.005 each
  // A motor at 90 %: the same command gives 90 % of the torque, up to 90 % of the limit.
  ASSERT_TRUE(varied->ResetToStandingPose(&error)) << error;
  std::array<double, kNumMotors> torque{};
  torque[3] = 50.0;  // left knee
  torque[0] = 1000.0;  // left hip roll, beyond its 112.5 N m limit
  varied->SetMotorTorques(torque);
  varied->Step();
  robot_output_t out{};
  varied->ReadRobotOutput(&out);
  EXPECT_NEAR(out.motor_torque[3], 45.0, 1e-9);
  EXPECT_NEAR(out.motor_torque[0], 0.9 * 112.5, 1e-9);
}

TEST(ModelVariationApply, EveryDrawLeavesCassieStandingOnThePads) {
  for (uint64_t seed : {11u, 12u, 13u}) {
    auto sim = Load();
    ASSERT_TRUE(sim);
    std::string error;
    ASSERT_TRUE(sim->ApplyVariation(DrawModelVariation(sim->model(), seed), &error)) << error;
    ASSERT_TRUE(sim->ResetToStandingPose(&error)) << "draw " << seed << ": " << error;
    for (int k = 0; k < 40; ++k) sim->Step();  // 20 ms: the feet settle into the pads, too short to sag
    ground_truth_t t{};
    sim->ReadGroundTruth(&t);
    EXPECT_GT(t.pelvis_position[2], 0.9) << "draw " << seed;
    int feet = 0;
    for (bool c : t.foot_in_contact) feet += c;
    EXPECT_EQ(feet, 4) << "draw " << seed << ": every foot point on a pad";
  }
}

// The held-out examples of tools/scenario/variations/ load and apply.
TEST(ModelVariationFile, ShippedExamplesLoadAndApply) {
  for (const char* name : {"pelvis_heavy", "weak_motors", "com_forward", "unknown_delay"}) {
    SCOPED_TRACE(name);
    const ModelVariation v = LoadModelVariationFile(std::string(CSB_VARIATION_DIR) + "/" + name + ".yaml");
    auto sim = Load();
    ASSERT_TRUE(sim);
    std::string error;
    EXPECT_TRUE(sim->ApplyVariation(v, &error)) << error;
  }
  EXPECT_EQ(DelayStepsOf(LoadModelVariationFile(std::string(CSB_VARIATION_DIR) + "/unknown_delay.yaml"), 0.0005), 3);
  EXPECT_THROW(LoadModelVariationFile("/nonexistent/variation.yaml"), ConfigError);
}

TEST(ModelVariationApply, OutOfRangeScaleIsRefused) {
  auto sim = Load();
  ASSERT_TRUE(sim);
  ModelVariation v;
  v.body_mass_scale = {{"no_such_body", 1.0}};
  std::string error;
  EXPECT_FALSE(sim->ApplyVariation(v, &error));
  EXPECT_NE(error.find("no_such_body"), std::string::npos) << error;
  v.body_mass_scale = {{"board", 1.0}};  // the board's mass is board_mass, not a robot body
  EXPECT_FALSE(sim->ApplyVariation(v, &error));
  ModelVariation spring;
  spring.spring_stiffness_scale = 3.0;
  EXPECT_FALSE(sim->ApplyVariation(spring, &error));
  EXPECT_NE(error.find("spring"), std::string::npos) << error;
}

TEST(SensorBias, AddedExactlyWithTheNoiseOff) {
  SensorNoiseConfig off;
  off.enabled = false;
  SensorModel sensors(off, 1);
  SensorBias bias;
  bias.gyro = {0.001, -0.002, 0.0087};
  bias.motor_encoder[2] = 0.0015;
  bias.joint_encoder[5] = -0.001;
  sensors.SetBias(bias);
  robot_output_t out{};
  out.imu_angular_velocity[2] = 0.5;
  out.motor_position[2] = 0.4;
  out.joint_position[5] = -1.5;
  sensors.Corrupt(&out);
  EXPECT_DOUBLE_EQ(out.imu_angular_velocity[0], 0.001);
  EXPECT_DOUBLE_EQ(out.imu_angular_velocity[2], 0.5087);
  EXPECT_DOUBLE_EQ(out.motor_position[2], 0.4015);
  EXPECT_DOUBLE_EQ(out.joint_position[5], -1.501);
  EXPECT_DOUBLE_EQ(out.motor_position[0], 0.0);
}

TEST(TransportDelay, RoundedToSimulationSteps) {
  ModelVariation v;
  v.transport_delay_s = 0.0016;
  EXPECT_EQ(DelayStepsOf(v, 0.0005), 3);
  v.transport_delay_s = 0.002;
  EXPECT_EQ(DelayStepsOf(v, 0.0005), 4);
}

}  // namespace
}  // namespace csb
