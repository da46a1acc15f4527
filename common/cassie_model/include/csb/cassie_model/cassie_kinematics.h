// Kinematics of the reduced Cassie model: one preallocated CassieKinematics per user, filled by UpdateKinematics.
//
// Usage (no allocation after construction, safe at 2 kHz):
//   const CassieModel model = CassieModel::FromUrdfFile(path);   // once
//   CassieKinematics kin;                                       // once
//   UpdateKinematics(model, q, v, &kin);                        // every tick
//   kin.contact_position[kLeftToePoint], kin.com_jacobian, ...
// Spatial vectors (used by the dynamics) are in the world frame about the world origin: [angular; linear], where
// the linear part is the velocity of the body-fixed point currently at the world origin.
#pragma once

#include <csb/eigen_init.h>
#include <array>

#include "csb/cassie_model/cassie_model.h"
#include "csb/cassie_model/cassie_types.h"

namespace csb::cassie_model {

struct CassieKinematics {
  // Inputs of the last update (quaternion normalised).
  ConfigVector q = ConfigVector::Zero();
  VelocityVector v = VelocityVector::Zero();

  // Moving bodies (0 pelvis, CassieModel::JointBody(j)): pose in the world, world joint axis, spatial velocity.
  std::array<Eigen::Matrix3d, kNumBodies> body_rotation = csb::IdentityArray<Eigen::Matrix3d, kNumBodies>();
  std::array<Eigen::Vector3d, kNumBodies> body_position = csb::ZeroArray<Eigen::Vector3d, kNumBodies>();
  // Unused for the pelvis.
  std::array<Eigen::Vector3d, kNumBodies> joint_axis_world = csb::ZeroArray<Eigen::Vector3d, kNumBodies>();
  std::array<Vector6d, kNumBodies> body_spatial_velocity = csb::ZeroArray<Vector6d, kNumBodies>();

  // Every URDF link (index as CassieModel::link), pose in the world.
  std::array<Eigen::Matrix3d, kMaxLinks> link_rotation = csb::IdentityArray<Eigen::Matrix3d, kMaxLinks>();
  std::array<Eigen::Vector3d, kMaxLinks> link_position = csb::ZeroArray<Eigen::Vector3d, kMaxLinks>();

  // Pelvis.
  Eigen::Quaterniond pelvis_orientation = Eigen::Quaterniond::Identity();  // pelvis -> world
  Eigen::Matrix3d pelvis_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pelvis_angular_velocity_world = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector3d pelvis_angular_velocity_body = Eigen::Vector3d::Zero();   // rad/s, = v[3:6]

  // Centre of mass of the whole robot, world frame; com_velocity = com_jacobian * v.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  PointJacobian com_jacobian = PointJacobian::Zero();

  // The four foot contact points (csb::ContactPoint order), world frame; velocity = jacobian * v.
  std::array<Eigen::Vector3d, kNumContactPoints> contact_position =
      csb::ZeroArray<Eigen::Vector3d, kNumContactPoints>();
  std::array<Eigen::Vector3d, kNumContactPoints> contact_velocity =
      csb::ZeroArray<Eigen::Vector3d, kNumContactPoints>();
  std::array<PointJacobian, kNumContactPoints> contact_jacobian = csb::ZeroArray<PointJacobian, kNumContactPoints>();

  // Workspace for the centre of mass: subtree mass and first moment (sum m c, world) per body.
  std::array<double, kNumBodies> subtree_mass{};
  std::array<Eigen::Vector3d, kNumBodies> subtree_first_moment = csb::ZeroArray<Eigen::Vector3d, kNumBodies>();
};

// Fills everything in `kin` from q and v. The quaternion q[3:7] is normalised first (a zero quaternion is taken as
// identity). Allocation-free.
void UpdateKinematics(const CassieModel& model, const ConfigVector& q, const VelocityVector& v,
                      CassieKinematics* kin);

// Jacobian (3 x nv) of the world-frame velocity of a point fixed to `body`, given by its current world position.
// Needs a previous UpdateKinematics. Allocation-free.
void ComputePointJacobian(const CassieModel& model, const CassieKinematics& kin, int body,
                          const Eigen::Vector3d& world_point, PointJacobian* jacobian);

// q advanced by v over dt: position += v_lin dt, orientation *= exp(omega_body dt), joints += rates dt (the same
// rule as MuJoCo's mj_integratePos for a free joint). Used for finite differences and by the estimator.
ConfigVector IntegrateConfiguration(const ConfigVector& q, const VelocityVector& v, double dt);

// A unit quaternion w, x, y, z from q[3:7].
Eigen::Quaterniond PelvisQuaternion(const ConfigVector& q);

}  // namespace csb::cassie_model
