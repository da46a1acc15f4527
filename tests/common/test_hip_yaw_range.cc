// kHipYawRange (csb/cassie_joints.h) is the hip-yaw joint range of both models: the reduced URDF and the MuJoCo
// scene's Cassie.
#include <csb/cassie_joints.h>

#include <string>

#include <gtest/gtest.h>

#include <csb/mujoco/mujoco_handles.h>

namespace csb {
namespace {

void ExpectHipYawRange(const std::string& file) {
  std::string error;
  const MjModelPtr m = LoadMjModel(std::string(CSB_MODEL_DIR) + "/" + file, &error);
  ASSERT_TRUE(m) << error;
  for (const char* name : {"left_hip_yaw", "right_hip_yaw"}) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, name);
    ASSERT_GE(j, 0) << file << ": " << name;
    EXPECT_NEAR(m->jnt_range[2 * j], -kHipYawRange, 1e-9) << file << ": " << name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], kHipYawRange, 1e-9) << file << ": " << name;
  }
}

TEST(HipYawRange, IsTheMujocoModelsRange) { ExpectHipYawRange("cassie.xml"); }
TEST(HipYawRange, IsTheReducedUrdfsLimit) { ExpectHipYawRange("cassie_reduced.urdf"); }

}  // namespace
}  // namespace csb
