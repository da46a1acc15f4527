// Balance-QP instances for the qp tests and bench_qp: random contact geometries of the two feet and random
// physics (wrench, friction, Jacobian, limits), and a smooth 2 kHz sequence like consecutive control ticks.
#pragma once

#include <random>

#include "csb/qp/balance_qp_builder.h"

namespace csb::qp::testing {

// The weights of the standing-Cassie teaching controller (force 10, torque 1, force norm 0.1), with a small
// edge regularisation.
BalanceQpWeights TeachingWeights();

struct RandomBalanceOptions {
  bool tilted_contacts = true;        // contact normals tilted up to 0.15 rad
  bool lifted_contacts = true;        // now and then a contact carries no force
  bool normal_force_limits = true;    // now and then a minimum and a maximum normal force
};

// One random tick: feet anywhere on the board, CoM 0.8-0.95 m above, mu in [0.3, 1.0], Jc^T entries in
// [-0.6, 0.6] m, torque limits 20-100 % of the motors' limits, desired wrench around the weight.
BalanceQpInput RandomBalanceInput(std::mt19937* rng, const RandomBalanceOptions& options = {});

// A smooth riding motion sampled at 2 kHz: pads swinging in yaw, CoM swaying, wrench and hip torques
// oscillating. At(tick) is deterministic for a given seed.
class BalanceTrajectory {
 public:
  explicit BalanceTrajectory(unsigned seed);
  BalanceQpInput At(int tick) const;

 private:
  BalanceQpInput base_;
  ContactJacobianTranspose jacobian_drift_ = ContactJacobianTranspose::Zero();
  double phase_;
};

}  // namespace csb::qp::testing
