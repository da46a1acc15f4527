// The estimated state the balance law acts on and the safety monitor judges, in the reduced model's coordinates.
#pragma once

#include <csb/cassie_model/cassie_types.h>

namespace csb::controller {

struct BalanceState {
  // Pelvis position (3), orientation w, x, y, z (4), the 14 leg joints.
  cassie_model::ConfigVector q = cassie_model::ConfigVector::Zero();
  // Pelvis velocity (3, world), angular velocity (3, pelvis frame), the leg joints.
  cassie_model::VelocityVector v = cassie_model::VelocityVector::Zero();
  double psi = 0.0;                // measured rotor angle: pelvis yaw relative to the board
  double psi_rate = 0.0;
};

}  // namespace csb::controller
