#include "csb/cassie_model/achilles_loop.h"

#include <cmath>

#include <csb/geometry.h>

namespace csb::cassie_model {
namespace {

struct Frame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Frame operator*(const Frame& other) const {
    return {rotation * other.rotation, translation + rotation * other.translation};
  }
  Eigen::Vector3d Apply(const Eigen::Vector3d& p) const { return translation + rotation * p; }
  Eigen::Vector3d ApplyInverse(const Eigen::Vector3d& p) const { return rotation.transpose() * (p - translation); }
};

Joint LegJoint(Leg leg, Joint left_joint) {
  return static_cast<Joint>(static_cast<int>(left_joint) + kJointsPerLeg * static_cast<int>(leg));
}

// The origin frame of joint j in its parent body (q = 0), and the rotation by `angle` about its axis.
Frame JointOrigin(const CassieModel& model, Joint j) {
  const BodyJoint& bj = model.body_joint(CassieModel::JointBody(j));
  return {bj.origin_rotation, bj.origin_translation};
}
Frame JointRotation(const CassieModel& model, Joint j, double angle) {
  return {Eigen::AngleAxisd(angle, model.body_joint(CassieModel::JointBody(j)).axis).toRotationMatrix(),
          Eigen::Vector3d::Zero()};
}

const LinkFrame& HeelSpringLink(const CassieModel& model, Leg leg) {
  const char* name = leg == Leg::kLeft ? "left_heel_spring" : "right_heel_spring";
  const int index = model.FindLink(name);
  if (index < 0) throw CassieModelError(std::string("achilles loop: link '") + name + "' is missing from the model");
  const LinkFrame& link = model.link(index);
  if (link.body != CassieModel::JointBody(LegJoint(leg, kLeftTarsus))) {
    throw CassieModelError(std::string("achilles loop: link '") + name + "' is not fixed to the tarsus");
  }
  return link;
}

Eigen::Vector3d ThighAnchor(const AchillesGeometry& geometry, Leg leg) {
  return {0, 0, leg == Leg::kLeft ? geometry.thigh_anchor_z : -geometry.thigh_anchor_z};
}

Eigen::Vector3d HeelAnchor(const AchillesGeometry& geometry, Leg leg) {
  Eigen::Vector3d anchor = geometry.heel_anchor;
  if (leg == Leg::kRight) anchor.z() = -anchor.z();
  return anchor;
}

// Thigh frame -> tarsus joint frame at tarsus angle 0.
Frame ThighToTarsusOrigin(const CassieModel& model, Leg leg, double knee, double shin) {
  const Joint k = LegJoint(leg, kLeftKnee), s = LegJoint(leg, kLeftShin), t = LegJoint(leg, kLeftTarsus);
  return JointOrigin(model, k) * JointRotation(model, k, knee) * JointOrigin(model, s) *
         JointRotation(model, s, shin) * JointOrigin(model, t);
}

// The angle about unit axis u that puts point h (rotating) at distance `length` from the fixed point d.
LoopClosure SolveCircle(const Eigen::Vector3d& u, const Eigen::Vector3d& h, const Eigen::Vector3d& d, double length,
                        double reference) {
  const Eigen::Vector3d h_par = u.dot(h) * u;
  const Eigen::Vector3d h_perp = h - h_par;
  const double a = d.dot(h_perp);
  const double b = d.dot(u.cross(h_perp));
  const double k = 0.5 * (h.squaredNorm() + d.squaredNorm() - length * length) - d.dot(h_par);
  const double r = std::hypot(a, b);
  if (!(r > 1e-12) || std::abs(k) > r) return {};
  const double center = std::atan2(b, a);
  const double offset = std::acos(k / r);
  auto wrap_near = [reference](double angle) { return reference + WrapAngle(angle - reference); };
  const double first = wrap_near(center + offset);
  const double second = wrap_near(center - offset);
  return {std::abs(first - reference) <= std::abs(second - reference) ? first : second, true};
}

}  // namespace

LoopClosure SolveTarsusFromAchilles(const CassieModel& model, Leg leg, double knee, double shin, double heel_spring,
                                    const AchillesGeometry& geometry) {
  const LinkFrame& heel = HeelSpringLink(model, leg);
  const Frame heel_frame{heel.rotation * Eigen::AngleAxisd(heel_spring, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                         heel.translation};
  const Eigen::Vector3d h = heel_frame.Apply(HeelAnchor(geometry, leg));  // in the tarsus body frame
  const Eigen::Vector3d d = ThighToTarsusOrigin(model, leg, knee, shin).ApplyInverse(ThighAnchor(geometry, leg));
  const Eigen::Vector3d& u = model.body_joint(CassieModel::JointBody(LegJoint(leg, kLeftTarsus))).axis;
  return SolveCircle(u, h, d, geometry.rod_length, kNominalTarsus);
}

LoopClosure SolveHeelSpringFromAchilles(const CassieModel& model, Leg leg, double knee, double shin, double tarsus,
                                        const AchillesGeometry& geometry) {
  const LinkFrame& heel = HeelSpringLink(model, leg);
  const Joint t = LegJoint(leg, kLeftTarsus);
  const Frame thigh_to_heel = ThighToTarsusOrigin(model, leg, knee, shin) * JointRotation(model, t, tarsus) *
                              Frame{heel.rotation, heel.translation};
  const Eigen::Vector3d d = thigh_to_heel.ApplyInverse(ThighAnchor(geometry, leg));
  return SolveCircle(Eigen::Vector3d::UnitZ(), HeelAnchor(geometry, leg), d, geometry.rod_length, 0.0);
}

double AchillesLoopGap(const CassieModel& model, Leg leg, double knee, double shin, double tarsus,
                       double heel_spring, const AchillesGeometry& geometry) {
  const LinkFrame& heel = HeelSpringLink(model, leg);
  const Joint t = LegJoint(leg, kLeftTarsus);
  const Frame thigh_to_heel = ThighToTarsusOrigin(model, leg, knee, shin) * JointRotation(model, t, tarsus) *
                              Frame{heel.rotation, heel.translation} *
                              Frame{Eigen::AngleAxisd(heel_spring, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                    Eigen::Vector3d::Zero()};
  return (thigh_to_heel.Apply(HeelAnchor(geometry, leg)) - ThighAnchor(geometry, leg)).norm() - geometry.rod_length;
}

}  // namespace csb::cassie_model
