#include <csb/eigen_init.h>
#include "csb/cassie_model/cassie_model.h"

#include <fstream>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

namespace csb::cassie_model {
namespace {

constexpr std::string_view kImuLinkName = "imu";

struct Transform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Transform operator*(const Transform& other) const {
    return {rotation * other.rotation, translation + rotation * other.translation};
  }
};

Transform ToTransform(const urdf::Pose& pose) {
  Transform t;
  // Eigen's constructor takes w first; urdfdom keeps the quaternion normalised from rpy.
  t.rotation = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

const char* JointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

int JointIndex(const std::string& name) {
  for (int j = 0; j < kNumLegJoints; ++j) {
    if (kJointNames[j] == name) return j;
  }
  return -1;
}

}  // namespace

// Walks the URDF tree once, turning it into moving bodies with fused fixed links.
class CassieModelBuilder {
 public:
  CassieModelBuilder(const urdf::ModelInterface& urdf, std::string source) : urdf_(urdf), source_(std::move(source)) {
    for (int b = 0; b < kNumBodies; ++b) {
      first_moment_[b].setZero();
      inertia_about_origin_[b].setZero();
    }
  }

  CassieModel Build() {
    CheckJoints();
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) Fail("has no root link");
    model_.pelvis_link_ = 0;
    AddLink(*root, 0, Transform{});
    body_seen_[0] = true;
    for (int j = 0; j < kNumLegJoints; ++j) {
      if (!body_seen_[CassieModel::JointBody(static_cast<Joint>(j))]) {
        Fail("joint '" + std::string(kJointNames[j]) + "' is not connected to the root link");
      }
    }
    FinishInertias();
    FindNamedLinks();
    return model_;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw CassieModelError("URDF '" + source_ + "': " + what);
  }

  // Every named joint present and revolute; no other joint may move.
  void CheckJoints() {
    for (int j = 0; j < kNumLegJoints; ++j) {
      const std::string name(kJointNames[j]);
      const urdf::JointConstSharedPtr joint = urdf_.getJoint(name);
      if (!joint) Fail("joint '" + name + "' is missing");
      if (joint->type != urdf::Joint::REVOLUTE) {
        Fail("joint '" + name + "' has type " + JointTypeName(joint->type) + ", expected revolute");
      }
      if (!joint->limits) Fail("joint '" + name + "' has no <limit>");
      if (!(joint->limits->lower < joint->limits->upper)) Fail("joint '" + name + "' has lower limit >= upper");
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (axis.norm() < 1e-9) Fail("joint '" + name + "' has a zero axis");
      model_.joint_limits_[j] = {joint->limits->lower, joint->limits->upper, joint->limits->effort,
                                 joint->limits->velocity};
    }
    for (const auto& [name, joint] : urdf_.joints_) {
      if (joint->type != urdf::Joint::FIXED && JointIndex(name) < 0) {
        Fail("unexpected movable joint '" + name + "' of type " + JointTypeName(joint->type) +
             " (only the 14 leg joints of csb::kJointNames may move)");
      }
    }
  }

  // Adds `link` (rigidly attached to `body` at `body_T_link`) and recurses into its children.
  void AddLink(const urdf::Link& link, int body, const Transform& body_T_link) {
    if (model_.num_links_ >= kMaxLinks) Fail("has more than " + std::to_string(kMaxLinks) + " links");
    LinkFrame& frame = model_.links_[model_.num_links_++];
    frame.name = link.name;
    frame.body = body;
    frame.rotation = body_T_link.rotation;
    frame.translation = body_T_link.translation;
    AddInertia(link, body, body_T_link);
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (!child) Fail("joint '" + joint->name + "' names a missing child link");
      const Transform body_T_joint = body_T_link * ToTransform(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        AddLink(*child, body, body_T_joint);
        continue;
      }
      const int j = JointIndex(joint->name);
      const int child_body = CassieModel::JointBody(static_cast<Joint>(j));
      if (child_body <= body) {
        Fail("joint '" + joint->name + "' comes before its parent in the csb::Joint order");
      }
      BodyJoint& bj = model_.body_joints_[child_body];
      bj.parent_body = body;
      bj.origin_rotation = body_T_joint.rotation;
      bj.origin_translation = body_T_joint.translation;
      bj.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
      body_seen_[child_body] = true;
      AddLink(*child, child_body, Transform{});
    }
  }

  // Accumulates mass, first moment and inertia about the body origin, all in the body frame.
  void AddInertia(const urdf::Link& link, int body, const Transform& body_T_link) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (in.mass < 0) Fail("link '" + link.name + "' has negative mass");
    const Transform body_T_inertial = body_T_link * ToTransform(in.origin);
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d rotated = body_T_inertial.rotation * inertia * body_T_inertial.rotation.transpose();
    const Eigen::Vector3d c = body_T_inertial.translation;
    const Eigen::Matrix3d parallel_axis = in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    mass_[body] += in.mass;
    first_moment_[body] += in.mass * c;
    inertia_about_origin_[body] += rotated + parallel_axis;
  }

  void FinishInertias() {
    model_.total_mass_ = 0;
    for (int b = 0; b < kNumBodies; ++b) {
      if (mass_[b] <= 0) Fail("moving body " + std::to_string(b) + " (with its fixed links) has no mass");
      BodyInertia& bi = model_.body_inertias_[b];
      bi.mass = mass_[b];
      bi.com = first_moment_[b] / mass_[b];
      const Eigen::Vector3d& c = bi.com;
      bi.inertia_about_com =
          inertia_about_origin_[b] - mass_[b] * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      model_.total_mass_ += mass_[b];
    }
  }

  void FindNamedLinks() {
    model_.imu_link_ = model_.FindLink(kImuLinkName);
    if (model_.imu_link_ < 0) Fail("link '" + std::string(kImuLinkName) + "' is missing");
    for (int p = 0; p < kNumContactPoints; ++p) {
      model_.contact_links_[p] = model_.FindLink(kContactPointNames[p]);
      if (model_.contact_links_[p] < 0) Fail("contact link '" + std::string(kContactPointNames[p]) + "' is missing");
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
  CassieModel model_;
  std::array<bool, kNumBodies> body_seen_{};
  std::array<double, kNumBodies> mass_{};
  std::array<Eigen::Vector3d, kNumBodies> first_moment_ = csb::ZeroArray<Eigen::Vector3d, kNumBodies>();
  std::array<Eigen::Matrix3d, kNumBodies> inertia_about_origin_ = csb::ZeroArray<Eigen::Matrix3d, kNumBodies>();
};

CassieModel CassieModel::FromUrdfString(const std::string& urdf_xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  if (!urdf) throw CassieModelError("URDF '" + source + "': not a valid URDF document (urdfdom could not parse it)");
  CassieModelBuilder builder(*urdf, source);
  return builder.Build();
}

CassieModel CassieModel::FromUrdfFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw CassieModelError("URDF '" + path + "': cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return FromUrdfString(text.str(), path);
}

int CassieModel::FindLink(std::string_view name) const {
  for (int i = 0; i < num_links_; ++i) {
    if (links_[i].name == name) return i;
  }
  return -1;
}

std::string DefaultReducedUrdfPath() {
#ifdef CSB_MODEL_DIR
  return std::string(CSB_MODEL_DIR) + "/cassie_reduced.urdf";
#else
  return "models/cassie_reduced.urdf";
#endif
}

}  // namespace csb::cassie_model
