#include "csb/estimator/estimator_config.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include "loaded_mujoco_board.h"

#include <cmath>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

namespace csb::estimator {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EstimatorConfig, ShippedFileLoads) {
  const EstimatorConfig c = LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH);
  EXPECT_NEAR(c.pelvis_noise.gyro, 5e-4, 1e-12);
  EXPECT_NEAR(c.pelvis_noise.accel, 1e-2, 1e-12);
  EXPECT_NEAR(c.imu_position_in_pelvis.z(), -0.07996, 1e-9);
  EXPECT_FALSE(DescribeConfig(c).empty());
}

TEST(EstimatorConfig, BoardGeometryMatchesTheMujocoBoard) {
  const EstimatorConfig c = LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH);
  std::string error;
  const MjModelPtr m = LoadMjModel(CSB_SNAKEBOARD_XML /* the board alone on flat ground */, &error);
  ASSERT_TRUE(m) << error;
  const int front = mj_name2id(m.get(), mjOBJ_BODY, "pad_front");
  const int back = mj_name2id(m.get(), mjOBJ_BODY, "pad_back");
  const int wheel_body = mj_name2id(m.get(), mjOBJ_BODY, "wheel_front_left");
  const int wheel_geom = mj_name2id(m.get(), mjOBJ_GEOM, "wheel_front_left");
  const int pad_top = mj_name2id(m.get(), mjOBJ_GEOM, "pad_front_top");
  ASSERT_GE(front, 0);
  ASSERT_GE(back, 0);
  ASSERT_GE(wheel_body, 0);
  ASSERT_GE(wheel_geom, 0);
  EXPECT_NEAR(c.board.half_length, m->body_pos[3 * front], 1e-9);
  EXPECT_NEAR(c.board.half_length, -m->body_pos[3 * back], 1e-9);
  // The wheels sink into the ground under load, so they roll on a radius a little under the sphere's.
  EXPECT_LT(c.board.wheel_radius, m->geom_size[3 * wheel_geom]);
  EXPECT_NEAR(c.board.wheel_track, 2.0 * m->body_pos[3 * wheel_body + 1], 1e-9);
  // Contact points are foot spheres of radius 0.02 resting on the pad top: board origin + pad offset + half height.
  const MjDataPtr d = MakeMjData(m.get());
  mj_forward(m.get(), d.get());
  const double pad_top_z = d->geom_xpos[3 * pad_top + 2] + m->geom_size[3 * pad_top + 2];
  EXPECT_NEAR(c.board.contact_point_height, pad_top_z + 0.02, 1e-6);
}

// The board's forward speed over the wheel rate, Cassie's weight on the pads, is the radius the odometry must use:
// a 3 % error there is a 3 % error of the yaw rate the wheels imply, which the gyro bias state then absorbs (heading
// drift in every turn).
TEST(EstimatorConfig, WheelRadiusIsTheRadiusTheMujocoWheelsRollOn) {
  const EstimatorConfig c = LoadEstimatorConfig(CSB_ESTIMATOR_CONFIG_PATH);
  std::string error;
  const MjModelPtr m = test_support::LoadLoadedBoard(CSB_SNAKEBOARD_XML, CSB_RIDING_SCENE_XML, &error);
  ASSERT_TRUE(m) << error;
  const MjDataPtr d = MakeMjData(m.get());
  const int board = mj_name2id(m.get(), mjOBJ_BODY, "board");
  const int wheel = mj_name2id(m.get(), mjOBJ_JOINT, "wheel_front_left");
  ASSERT_GE(board, 0);
  ASSERT_GE(wheel, 0);
  const int board_dof = m->jnt_dofadr[m->body_jntadr[board]];
  const int wheel_qpos = m->jnt_qposadr[wheel];
  // Settle on the wheels, then roll along the board's axis (world +y in the default pose) at 0.5 m/s.
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());
  d->qvel[board_dof + 1] = 0.5;
  for (int i = 0; i < 1000; ++i) mj_step(m.get(), d.get());  // the wheels spin up to rolling
  const double y0 = d->qpos[m->jnt_qposadr[m->body_jntadr[board]] + 1];
  const double angle0 = d->qpos[wheel_qpos];
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());
  const double travelled = d->qpos[m->jnt_qposadr[m->body_jntadr[board]] + 1] - y0;
  const double turned = d->qpos[wheel_qpos] - angle0;
  ASSERT_GT(travelled, 0.2);
  EXPECT_NEAR(c.board.wheel_radius, travelled / turned, 2e-4) << "travelled " << travelled << " m";
}

TEST(EstimatorConfig, MissingFieldNamesTheField) {
  std::string text = ReadText(CSB_ESTIMATOR_CONFIG_PATH);
  text = std::regex_replace(text, std::regex("  wheel_track:[^\n]*\n"), "");
  try {
    ParseEstimatorConfig(text, "test.yaml");
    FAIL() << "a config without board.wheel_track was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("board.wheel_track"), std::string::npos) << e.what();
  }
}

TEST(EstimatorConfig, BadValuesAreRefused) {
  const std::string text = ReadText(CSB_ESTIMATOR_CONFIG_PATH);
  EXPECT_THROW(ParseEstimatorConfig(std::regex_replace(text, std::regex("wheel_radius: 0.034"), "wheel_radius: -1"),
                                    "t"), ConfigError);
  EXPECT_THROW(ParseEstimatorConfig(std::regex_replace(text, std::regex("gyro_std: 0.0005 "), "gyro_std: abc "), "t"),
               ConfigError);
  EXPECT_THROW(ParseEstimatorConfig(std::regex_replace(text, std::regex("\\[0.03155, 0.0, -0.07996\\]"), "[1, 2]"),
                                    "t"), ConfigError);
  EXPECT_THROW(ParseEstimatorConfig("[not, a, map]", "t"), ConfigError);
  EXPECT_THROW(LoadEstimatorConfig("/nonexistent/estimator.yaml"), ConfigError);
}

}  // namespace
}  // namespace csb::estimator
