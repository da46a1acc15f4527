// Joint-space dynamics of the reduced Cassie model, from a CassieKinematics filled by UpdateKinematics:
//   M(q) vdot + bias(q, v) = tau (+ J^T f)
// with M the 20 x 20 mass matrix (composite rigid body algorithm) and bias = Coriolis/centrifugal + gravity
// (recursive Newton-Euler with vdot = 0), both in the velocity coordinates of cassie_types.h. These match
// MuJoCo's qM (mj_fullM) and qfrc_bias for the same model without armature: rotor inertia (armature) and joint
// damping/springs are not part of this rigid-body model; the controller adds them where it needs them.
#pragma once

#include <csb/eigen_init.h>
#include <array>

#include "csb/cassie_model/cassie_kinematics.h"
#include "csb/cassie_model/cassie_model.h"

namespace csb::cassie_model {

struct CassieDynamics {
  MassMatrix mass_matrix = MassMatrix::Zero();
  VelocityVector bias = VelocityVector::Zero();

  // Workspace: per-body spatial inertia (world frame, about the world origin), composite inertia, RNEA terms.
  std::array<Matrix6d, kNumBodies> spatial_inertia = csb::ZeroArray<Matrix6d, kNumBodies>();
  std::array<Matrix6d, kNumBodies> composite_inertia = csb::ZeroArray<Matrix6d, kNumBodies>();
  std::array<Vector6d, kNumBodies> spatial_acceleration = csb::ZeroArray<Vector6d, kNumBodies>();
  std::array<Vector6d, kNumBodies> spatial_force = csb::ZeroArray<Vector6d, kNumBodies>();
};

// Fills dyn->mass_matrix. Allocation-free.
void ComputeMassMatrix(const CassieModel& model, const CassieKinematics& kin, CassieDynamics* dyn);

// Fills dyn->bias (gravity from model.gravity(), velocities from kin.v). Allocation-free.
void ComputeBiasForces(const CassieModel& model, const CassieKinematics& kin, CassieDynamics* dyn);

}  // namespace csb::cassie_model
