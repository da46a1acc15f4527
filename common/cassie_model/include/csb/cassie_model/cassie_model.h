// The immutable reduced Cassie model, built once from models/cassie_reduced.urdf (urdfdom).
//
// Fixed links of the URDF (knee spring, heel spring, contact points, IMU) are fused into the moving body they hang
// from: their inertia is added to that body and their frame is kept as a LinkFrame, so every URDF link has a pose.
// Loading validates the file and throws CassieModelError naming the problem (missing file, unparsable URDF,
// missing joint or link, wrong joint type, bad tree order); nothing is validated per update.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include <csb/geometry.h>

#include "csb/cassie_model/cassie_types.h"

namespace csb::cassie_model {

class CassieModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The revolute joint that moves a body relative to its parent body (unused for the pelvis, body 0).
struct BodyJoint {
  int parent_body = -1;                                       // -1 for the pelvis
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();  // parent body frame -> body frame at q = 0
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();   // body origin in the parent body frame, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            // unit rotation axis, body frame
};

// Mass properties of a body with its fused fixed links, in the body frame.
struct BodyInertia {
  double mass = 0;                                          // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            // m
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();  // kg m^2
};

// A URDF link: the moving body it is rigidly attached to and its fixed pose in that body's frame.
struct LinkFrame {
  std::string name;
  int body = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

struct JointLimit {
  double lower = 0;     // rad
  double upper = 0;     // rad
  double effort = 0;    // joint-side N m (0 for the passive shin and tarsus)
  double velocity = 0;  // rad/s
};

class CassieModel {
 public:
  // Throws CassieModelError with a message naming the file and the problem.
  static CassieModel FromUrdfFile(const std::string& path);
  // `source` names the text in error messages.
  static CassieModel FromUrdfString(const std::string& urdf_xml, const std::string& source = "<string>");

  // Bodies: 0 is the pelvis (floating base), body JointBody(j) is moved by joint j.
  static constexpr int JointBody(Joint j) { return 1 + static_cast<int>(j); }
  const BodyJoint& body_joint(int body) const { return body_joints_[body]; }
  const BodyInertia& body_inertia(int body) const { return body_inertias_[body]; }
  double total_mass() const { return total_mass_; }

  int num_links() const { return num_links_; }
  const LinkFrame& link(int index) const { return links_[index]; }
  int FindLink(std::string_view name) const;  // -1 when absent
  int pelvis_link() const { return pelvis_link_; }
  int imu_link() const { return imu_link_; }
  int contact_link(ContactPoint point) const { return contact_links_[point]; }

  const JointLimit& joint_limit(Joint j) const { return joint_limits_[j]; }
  // Gravity in the world frame, m/s^2 (URDF has none: the MuJoCo default, -kGravity along z).
  const Eigen::Vector3d& gravity() const { return gravity_; }

 private:
  CassieModel() = default;
  friend class CassieModelBuilder;

  std::array<BodyJoint, kNumBodies> body_joints_{};
  std::array<BodyInertia, kNumBodies> body_inertias_{};
  double total_mass_ = 0;
  std::array<LinkFrame, kMaxLinks> links_{};
  int num_links_ = 0;
  int pelvis_link_ = -1;
  int imu_link_ = -1;
  std::array<int, kNumContactPoints> contact_links_{};
  std::array<JointLimit, kNumLegJoints> joint_limits_{};
  Eigen::Vector3d gravity_{0, 0, -kGravity};
};

// The path of models/cassie_reduced.urdf in the source tree when the build defines CSB_MODEL_DIR, else relative.
std::string DefaultReducedUrdfPath();

}  // namespace csb::cassie_model
