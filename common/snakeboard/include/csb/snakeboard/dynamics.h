// Equations of motion of the simplified snakeboard (Ostrowski, Lewis, Murray, Burdick 1994), derived from
//   T = 1/2 m (xd^2 + yd^2) + 1/2 J thd^2 + 1/2 Jr (thd + psid)^2 + 1/2 Jw ((thd + phibd)^2 + (thd + phifd)^2),
//   V = m g x sin(alpha)                                                            (paper eq. 26)
// and the no-slip constraints A(q) qd = 0 with rows
//   back:  -sin(theta + phi_b) xd + cos(theta + phi_b) yd - l cos(phi_b) thd = 0   (paper eq. 2)
//   front: -sin(theta + phi_f) xd + cos(theta + phi_f) yd + l cos(phi_f) thd = 0   (paper eq. 3 prints "- l")
// The mass matrix is constant, so M qdd = Q - dV/dq + A^T lambda has no velocity-product terms; the multipliers
// come from the differentiated constraints A qdd + Ad qd = 0, solved together with the group equations as one
// 5x5 linear system in (xdd, ydd, thdd, lambda_b, lambda_f), through its 2x2 Schur complement. The wheels' rolling
// losses (Parameters::rolling_resistance, rolling_damping) enter Q as a force along each axle's rolling direction. That system is
// regular in crab motion (phi_b = phi_f) and singular only when cos(phi_b) = cos(phi_f) = 0. See docs/snakeboard.md.
#pragma once

#include "csb/snakeboard/parameters.h"
#include "csb/snakeboard/state.h"
#include "csb/snakeboard/status.h"

namespace csb::snakeboard {

// Both |cos(phi)| below this count as the singular configuration (|phi| within about 0.06 deg of pi/2).
inline constexpr double kSingularCos = 1e-3;

// Rolling speed [m/s] below which the rolling resistance fades, as tanh(v / kRollingSmoothingSpeed): 76 % of it at
// 5 mm/s, 99.9 % at 2 cm/s. It keeps the equations smooth through v = 0 (a board comes to rest over about
// v0 / (g Crr) = 0.1 s at Crr 0.005 instead of chattering about zero); the price is a creep on a slope gentler
// than Crr, at v0 atanh(tan(alpha) / Crr) (2 mm/s on 0.002 rad at Crr 0.005) where a real board would stand.
inline constexpr double kRollingSmoothingSpeed = 0.005;

// True when both axles are (nearly) perpendicular to the board: the two constraints coincide.
bool IsSingular(double phi_b, double phi_f);

// Torque-driven form (paper eqs. 4-9): u = (u_psi, u_b, u_f) are the joint torques driving psi, phi_b, phi_f.
Status TorqueAccelerations(const Parameters& params, const State& state, const Vector3& torque,
                           Accelerations* out);

// Shape-prescribed form: psi, phi_b, phi_f and their derivatives are given; the shape entries of `state` are
// ignored and taken from `shape`. out->qdd's shape entries are shape.accel.
Status ShapeAccelerations(const Parameters& params, const State& state, const ShapeSample& shape,
                          Accelerations* out);

// Joint torques (u_psi, u_b, u_f) that realise the accelerations `acc` (eqs. 7-9 solved for u).
Vector3 JointTorques(const Parameters& params, const Accelerations& acc);

// Constraint residuals A(q) qd (back, front) [m/s].
Vector2 ConstraintResidual(const Parameters& params, const State& state);

double KineticEnergy(const Parameters& params, const State& state);
double PotentialEnergy(const Parameters& params, const State& state);

// Which velocities a projection may change.
enum class ProjectionMode {
  kAllVelocities,    // torque-driven: the kinetic-energy metric of all six velocities
  kGroupVelocities,  // shape prescribed: only (xd, yd, thd), shapes held
};

// Replaces qd by the closest velocity (in the kinetic-energy metric) that satisfies both constraints. This is
// the velocity jump an impulsive lateral force on the wheels would produce, so it never adds kinetic energy.
Status ProjectOntoConstraints(const Parameters& params, ProjectionMode mode, State* state);

}  // namespace csb::snakeboard
