// Cross-check against MuJoCo, an independent engine: MuJoCo loads the same URDF (its own parser, with a world
// link and a floating joint added so the pelvis gets a free joint) and both compute the same quantities at 1000
// random states inside the joint limits. The URDF has no armature, damping or springs, so qM and qfrc_bias are the
// rigid-body terms this library computes.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include "csb/cassie_model/cassie_dynamics.h"
#include "test_helpers.h"
#include "temp_path.h"

namespace csb::cassie_model {
namespace {

using testing::ReducedModel;

// The reduced URDF with a 'world' root and a floating joint to the pelvis, which MuJoCo turns into a free joint.
MjModelPtr LoadFloatingUrdfInMujoco() {
  std::ifstream file(DefaultReducedUrdfPath());
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  const std::string floating =
      "  <link name=\"world\"/>\n  <joint name=\"floating_base\" type=\"floating\">\n"
      "    <parent link=\"world\"/>\n    <child link=\"pelvis\"/>\n  </joint>\n</robot>";
  xml.replace(xml.rfind("</robot>"), 8, floating);
  // One file per process: ctest runs each case as a process of its own, in parallel, and a case reading the file
  // while another rewrites it read an empty document.
  const std::string path = csb::test::TempPath("cassie_reduced_floating.urdf");
  std::ofstream(path) << xml;
  std::string error;
  MjModelPtr m = LoadMjModel(path, &error);
  std::filesystem::remove(path);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

class MujocoCrossCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    mj_ = LoadFloatingUrdfInMujoco();
    ASSERT_NE(mj_, nullptr);
    data_ = MakeMjData(mj_.get());
    ASSERT_EQ(mj_->nq, kNq);
    ASSERT_EQ(mj_->nv, kNv);
    ASSERT_EQ(mj_->jnt_type[0], mjJNT_FREE);
    for (int j = 0; j < kNumLegJoints; ++j) {
      const int id = mj_name2id(mj_.get(), mjOBJ_JOINT, std::string(kJointNames[j]).c_str());
      ASSERT_GE(id, 0) << kJointNames[j];
      qpos_index_[j] = mj_->jnt_qposadr[id];
      dof_index_[j] = mj_->jnt_dofadr[id];
    }
    for (int i = 0; i < mj_->nv; ++i) ASSERT_EQ(mj_->dof_armature[i], 0.0) << "armature would enter qM";
  }

  // Our velocity index i -> MuJoCo dof index.
  int MjDof(int i) const { return i < kNumFloatingBaseDofs ? i : dof_index_[i - kNumFloatingBaseDofs]; }

  void SetMujocoState(const ConfigVector& q, const VelocityVector& v) {
    for (int i = 0; i < 7; ++i) data_->qpos[i] = q[i];
    for (int j = 0; j < kNumLegJoints; ++j) data_->qpos[qpos_index_[j]] = q[7 + j];
    for (int i = 0; i < kNv; ++i) data_->qvel[MjDof(i)] = v[i];
    mj_forward(mj_.get(), data_.get());
  }

  MjModelPtr mj_;
  MjDataPtr data_;
  std::array<int, kNumLegJoints> qpos_index_{};
  std::array<int, kNumLegJoints> dof_index_{};
};

TEST_F(MujocoCrossCheckTest, TotalMassAgrees) {
  EXPECT_NEAR(ReducedModel().total_mass(), mj_getTotalmass(mj_.get()), 1e-12 * mj_getTotalmass(mj_.get()));
}

TEST_F(MujocoCrossCheckTest, KinematicsAndDynamicsAgreeAtRandomStates) {
  const CassieModel& model = ReducedModel();
  testing::RandomState random(11);
  CassieKinematics kin;
  CassieDynamics dyn;
  std::vector<mjtNum> full_mass(kNv * kNv), jacp(3 * kNv);
  double link_error = 0, contact_error = 0, jacobian_error = 0, com_error = 0, com_jacobian_error = 0;
  double mass_error = 0, bias_error = 0, velocity_error = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const ConfigVector q = random.Config(model);
    const VelocityVector v = random.Velocity();
    UpdateKinematics(model, q, v, &kin);
    ComputeMassMatrix(model, kin, &dyn);
    ComputeBiasForces(model, kin, &dyn);
    SetMujocoState(q, v);

    for (int i = 0; i < model.num_links(); ++i) {
      const int body = mj_name2id(mj_.get(), mjOBJ_BODY, model.link(i).name.c_str());
      ASSERT_GE(body, 0) << model.link(i).name;
      const Eigen::Map<const Eigen::Vector3d> mj_position(data_->xpos + 3 * body);
      link_error = std::max(link_error, (kin.link_position[i] - mj_position).cwiseAbs().maxCoeff());
    }
    for (int p = 0; p < kNumContactPoints; ++p) {
      const int body = mj_name2id(mj_.get(), mjOBJ_BODY, std::string(kContactPointNames[p]).c_str());
      const Eigen::Map<const Eigen::Vector3d> mj_position(data_->xpos + 3 * body);
      contact_error = std::max(contact_error, (kin.contact_position[p] - mj_position).cwiseAbs().maxCoeff());
      mj_jac(mj_.get(), data_.get(), jacp.data(), nullptr, data_->xpos + 3 * body, body);
      Eigen::Vector3d mj_velocity = Eigen::Vector3d::Zero();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < kNv; ++c) {
          const double mj_value = jacp[r * kNv + MjDof(c)];
          jacobian_error = std::max(jacobian_error, std::abs(kin.contact_jacobian[p](r, c) - mj_value));
          mj_velocity[r] += mj_value * v[c];
        }
      }
      velocity_error = std::max(velocity_error, (kin.contact_velocity[p] - mj_velocity).cwiseAbs().maxCoeff());
    }
    const Eigen::Map<const Eigen::Vector3d> mj_com(data_->subtree_com + 3 * 0);
    com_error = std::max(com_error, (kin.com - mj_com).cwiseAbs().maxCoeff());
    mj_jacSubtreeCom(mj_.get(), data_.get(), jacp.data(), 0);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < kNv; ++c) {
        com_jacobian_error = std::max(com_jacobian_error, std::abs(kin.com_jacobian(r, c) - jacp[r * kNv + MjDof(c)]));
      }
    }

    mj_fullM(mj_.get(), full_mass.data(), data_->qM);
    double mass_scale = 0, bias_scale = 0, mass_diff = 0, bias_diff = 0;
    for (int r = 0; r < kNv; ++r) {
      for (int c = 0; c < kNv; ++c) {
        const double mj_value = full_mass[MjDof(r) * kNv + MjDof(c)];
        mass_scale = std::max(mass_scale, std::abs(mj_value));
        mass_diff = std::max(mass_diff, std::abs(dyn.mass_matrix(r, c) - mj_value));
      }
      const double mj_bias = data_->qfrc_bias[MjDof(r)];
      bias_scale = std::max(bias_scale, std::abs(mj_bias));
      bias_diff = std::max(bias_diff, std::abs(dyn.bias[r] - mj_bias));
    }
    mass_error = std::max(mass_error, mass_diff / mass_scale);
    bias_error = std::max(bias_error, bias_diff / bias_scale);
  }
  EXPECT_LT(link_error, 1e-9);
  EXPECT_LT(contact_error, 1e-9);
  EXPECT_LT(jacobian_error, 1e-9);
  EXPECT_LT(velocity_error, 1e-9);
  EXPECT_LT(com_error, 1e-9);
  EXPECT_LT(com_jacobian_error, 1e-9);
  EXPECT_LT(mass_error, 1e-9);
  EXPECT_LT(bias_error, 1e-9);
  // Largest disagreements over the 1000 states, for the record.
  RecordProperty("link_position_m", std::to_string(link_error));
  std::printf("largest |ours - MuJoCo| over 1000 states: link pos %.3g m, contact pos %.3g m, contact jac %.3g, "
              "contact vel %.3g m/s, CoM %.3g m, CoM jac %.3g, M %.3g (rel), bias %.3g (rel)\n",
              link_error, contact_error, jacobian_error, velocity_error, com_error, com_jacobian_error, mass_error,
              bias_error);
}

}  // namespace
}  // namespace csb::cassie_model
