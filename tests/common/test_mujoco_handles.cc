// The MuJoCo holders: loading with one error wording, data of the right sizes, freed by their owners.
#include <csb/mujoco/mujoco_handles.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "temp_path.h"

namespace csb {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = csb::test::TempPath(name);
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

constexpr char kPendulum[] = R"(<mujoco><worldbody><body name="arm"><joint name="hinge" type="hinge"/>
  <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.02"/></body></worldbody>
  <actuator><motor joint="hinge"/></actuator></mujoco>)";

TEST(MujocoHandles, LoadsAModelWithItsData) {
  std::string error;
  MjModelAndData mj = LoadMjModelAndData(WriteFile("pendulum.xml", kPendulum), &error);
  ASSERT_TRUE(mj) << error;
  EXPECT_EQ(mj.model->nq, 1);
  EXPECT_EQ(mj.model->nu, 1);
  mj.data->ctrl[0] = 1.0;
  mj_step(mj.model.get(), mj.data.get());
  EXPECT_GT(mj.data->qvel[0], 0.0);
  MjDataPtr second = MakeMjData(mj.model.get());  // another data of the same model, freed on its own
  ASSERT_TRUE(second);
  EXPECT_EQ(second->qvel[0], 0.0);
}

TEST(MujocoHandles, MissingFileNamesThePath) {
  std::string error;
  MjModelAndData mj = LoadMjModelAndData("/nonexistent/scene.xml", &error);
  EXPECT_FALSE(mj);
  EXPECT_FALSE(mj.model);
  EXPECT_FALSE(mj.data);
  EXPECT_NE(error.find("cannot load '/nonexistent/scene.xml'"), std::string::npos) << error;
}

TEST(MujocoHandles, BrokenFileGivesMujocosReason) {
  std::string error;
  const std::string path = WriteFile("broken.xml", "<mujoco><worldbody><body name='a'></worldbody>");
  EXPECT_FALSE(LoadMjModel(path, &error));
  EXPECT_NE(error.find("cannot load '" + path + "': "), std::string::npos) << error;
  EXPECT_GT(error.size(), ("cannot load '" + path + "': ").size()) << "MuJoCo's reason is missing";
}

}  // namespace
}  // namespace csb
