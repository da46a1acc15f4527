#include "csb/snakeboard/dynamics.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace csb::snakeboard {
namespace {

using Matrix23 = Eigen::Matrix<double, 2, 3>;
using Matrix26 = Eigen::Matrix<double, 2, 6>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// det(S) below this fraction of trace(S)^2: the Schur complement of the constraints is numerically singular.
constexpr double kSingularSchurRelative = 1e-12;

// The trigonometry of the two axle constraints at one configuration, computed once: the wheel directions
// theta + phi in the world and the pad angles phi on the board.
struct AxleAngles {
  double sin_world_b, cos_world_b, sin_world_f, cos_world_f;
  double sin_b, cos_b, sin_f, cos_f;
};

AxleAngles Axles(const Vector6& q) {
  AxleAngles t;
  t.sin_world_b = std::sin(q[kTheta] + q[kPhiB]);
  t.cos_world_b = std::cos(q[kTheta] + q[kPhiB]);
  t.sin_world_f = std::sin(q[kTheta] + q[kPhiF]);
  t.cos_world_f = std::cos(q[kTheta] + q[kPhiF]);
  t.sin_b = std::sin(q[kPhiB]);
  t.cos_b = std::cos(q[kPhiB]);
  t.sin_f = std::sin(q[kPhiF]);
  t.cos_f = std::cos(q[kPhiF]);
  return t;
}

// Constraint rows restricted to the group velocities (xd, yd, thd); the shape columns of A are zero.
Matrix23 GroupConstraint(double l, const AxleAngles& t) {
  Matrix23 a;
  a << -t.sin_world_b, t.cos_world_b, -l * t.cos_b, -t.sin_world_f, t.cos_world_f, l * t.cos_f;
  return a;
}

// d/dt(A) qd, the velocity-product term of the differentiated constraints.
Vector2 ConstraintRateTerm(double l, const AxleAngles& t, const Vector6& qd) {
  const double xd = qd[kX], yd = qd[kY], thd = qd[kTheta];
  const double rate_b = thd + qd[kPhiB], rate_f = thd + qd[kPhiF];
  Vector2 term;
  term[0] = -t.cos_world_b * rate_b * xd - t.sin_world_b * rate_b * yd + l * t.sin_b * qd[kPhiB] * thd;
  term[1] = -t.cos_world_f * rate_f * xd - t.sin_world_f * rate_f * yd - l * t.sin_f * qd[kPhiF] * thd;
  return term;
}

bool IsSingular(const AxleAngles& t) { return std::abs(t.cos_b) < kSingularCos && std::abs(t.cos_f) < kSingularCos; }

bool AllFinite(const State& state) { return state.q.allFinite() && state.qd.allFinite(); }

// The wheels' rolling losses as a generalized force on (x, y, theta): Q = sum_i J_i^T F_i, with J_i the Jacobian
// of axle point i (at -l and +l along the board) and F_i = -f_i e_i along its rolling direction
// e_i = (cos(theta + phi_i), sin(theta + phi_i)), f_i = Crr N tanh(v_i / v0) + (m / 2) b v_i, N = m g cos(alpha) / 2
// and v_i = e_i . pdot_i = xd cos(theta + phi_i) + yd sin(theta + phi_i) -+ l sin(phi_i) thd the axle's rolling
// speed. Then J_i^T e_i = (cos(theta + phi_i), sin(theta + phi_i), -+ l sin(phi_i)). F_i is along the wheel and
// the constraint force across it, so the two do not interact; the power -sum f_i v_i is never positive.
Vector3 RollingLoss(const Parameters& params, const AxleAngles& t, const Vector6& qd) {
  Vector3 loss = Vector3::Zero();
  if (params.rolling_resistance == 0.0 && params.rolling_damping == 0.0) return loss;
  const double dry = params.rolling_resistance * 0.5 * params.m * params.g * std::cos(params.incline);
  const double viscous = 0.5 * params.m * params.rolling_damping;
  const Vector3 direction_b(t.cos_world_b, t.sin_world_b, -params.l * t.sin_b);
  const Vector3 direction_f(t.cos_world_f, t.sin_world_f, params.l * t.sin_f);
  for (const Vector3* e : {&direction_b, &direction_f}) {
    const double v = e->dot(qd.head<3>());
    loss -= (dry * std::tanh(v / kRollingSmoothingSpeed) + viscous * v) * *e;
  }
  return loss;
}

// Solves diag(mass) gdd = force + Ag^T lambda together with Ag gdd = -Ad qd for (xdd, ydd, thdd, lambda_b,
// lambda_f). Both forms of the dynamics reduce to this with a different yaw inertia and yaw force; the rolling
// losses are added to the force here. The mass is
// diagonal, so the system is solved through its 2x2 Schur complement S = Ag M^-1 Ag^T:
// lambda = S^-1 (-Ad qd - Ag M^-1 force), gdd = M^-1 (force + Ag^T lambda).
Status SolveGroup(const Parameters& params, const Vector6& q, const Vector6& qd, const Vector3& mass,
                  const Vector3& force, Accelerations* out) {
  const AxleAngles axles = Axles(q);
  if (IsSingular(axles)) return Status::kSingularConfiguration;
  const Matrix23 a = GroupConstraint(params.l, axles);
  const Vector3 inverse_mass = mass.cwiseInverse();
  const Matrix23 a_minv = a * inverse_mass.asDiagonal();
  const Eigen::Matrix2d schur = a_minv * a.transpose();
  const double det = schur.determinant();
  // The two constraint rows (numerically) dependent: both axles across the board, their lines both on its long
  // axis, so the constraints no longer fix the motion.
  if (!(std::abs(det) > kSingularSchurRelative * schur.trace() * schur.trace())) {
    return Status::kSingularConfiguration;
  }
  const Vector3 total_force = force + RollingLoss(params, axles, qd);
  const Vector2 rhs = -ConstraintRateTerm(params.l, axles, qd) - a_minv * total_force;
  const Vector2 lambda = schur.inverse() * rhs;
  const Vector3 gdd = inverse_mass.cwiseProduct(total_force + a.transpose() * lambda);
  if (!gdd.allFinite() || !lambda.allFinite()) return Status::kSingularConfiguration;
  out->qdd.head<3>() = gdd;
  out->lambda = lambda;
  return Status::kOk;
}

double InclineForce(const Parameters& params) { return -params.m * params.g * std::sin(params.incline); }

Matrix6 MassMatrix(const Parameters& p) {
  Matrix6 mass = Matrix6::Zero();
  mass(kX, kX) = p.m;
  mass(kY, kY) = p.m;
  mass(kTheta, kTheta) = p.J + p.Jr + 2.0 * p.Jw;
  mass(kTheta, kPsi) = mass(kPsi, kTheta) = p.Jr;
  mass(kTheta, kPhiB) = mass(kPhiB, kTheta) = p.Jw;
  mass(kTheta, kPhiF) = mass(kPhiF, kTheta) = p.Jw;
  mass(kPsi, kPsi) = p.Jr;
  mass(kPhiB, kPhiB) = p.Jw;
  mass(kPhiF, kPhiF) = p.Jw;
  return mass;
}

}  // namespace

bool IsSingular(double phi_b, double phi_f) {
  return std::abs(std::cos(phi_b)) < kSingularCos && std::abs(std::cos(phi_f)) < kSingularCos;
}

Status TorqueAccelerations(const Parameters& params, const State& state, const Vector3& torque,
                           Accelerations* out) {
  if (!AllFinite(state) || !torque.allFinite()) return Status::kNonFiniteInput;
  // Eqs. 7-9 give each joint's absolute yaw acceleration from its torque; the board then feels -sum(u) (eq. 6).
  const Vector3 mass(params.m, params.m, params.J);
  const Vector3 force(InclineForce(params), 0.0, -torque.sum());
  const Status status = SolveGroup(params, state.q, state.qd, mass, force, out);
  if (status != Status::kOk) return status;
  const double thdd = out->qdd[kTheta];
  out->qdd[kPsi] = torque[kInputPsi] / params.Jr - thdd;
  out->qdd[kPhiB] = torque[kInputPhiB] / params.Jw - thdd;
  out->qdd[kPhiF] = torque[kInputPhiF] / params.Jw - thdd;
  return Status::kOk;
}

Status ShapeAccelerations(const Parameters& params, const State& state, const ShapeSample& shape,
                          Accelerations* out) {
  if (!AllFinite(state) || !shape.value.allFinite() || !shape.rate.allFinite() || !shape.accel.allFinite()) {
    return Status::kNonFiniteInput;
  }
  State full = state;
  SetShape(shape, &full);
  // With the shape prescribed, the yaw equation carries the whole yaw inertia and the shape accelerations
  // enter as a known yaw force.
  const Vector3 mass(params.m, params.m, params.J + params.Jr + 2.0 * params.Jw);
  const double shape_yaw =
      params.Jr * shape.accel[kInputPsi] + params.Jw * (shape.accel[kInputPhiB] + shape.accel[kInputPhiF]);
  const Vector3 force(InclineForce(params), 0.0, -shape_yaw);
  const Status status = SolveGroup(params, full.q, full.qd, mass, force, out);
  if (status != Status::kOk) return status;
  out->qdd.tail<3>() = shape.accel;
  return Status::kOk;
}

Vector3 JointTorques(const Parameters& params, const Accelerations& acc) {
  const double thdd = acc.qdd[kTheta];
  return Vector3(params.Jr * (thdd + acc.qdd[kPsi]), params.Jw * (thdd + acc.qdd[kPhiB]),
                 params.Jw * (thdd + acc.qdd[kPhiF]));
}

Vector2 ConstraintResidual(const Parameters& params, const State& state) {
  return GroupConstraint(params.l, Axles(state.q)) * state.qd.head<3>();
}

double KineticEnergy(const Parameters& params, const State& state) {
  return 0.5 * state.qd.dot(MassMatrix(params) * state.qd);
}

double PotentialEnergy(const Parameters& params, const State& state) {
  return params.m * params.g * state.q[kX] * std::sin(params.incline);
}

Status ProjectOntoConstraints(const Parameters& params, ProjectionMode mode, State* state) {
  if (!AllFinite(*state)) return Status::kNonFiniteInput;
  const AxleAngles axles = Axles(state->q);
  if (IsSingular(axles)) return Status::kSingularConfiguration;
  const Matrix23 a_group = GroupConstraint(params.l, axles);
  const Vector2 residual = a_group * state->qd.head<3>();
  if (mode == ProjectionMode::kGroupVelocities) {
    const Vector3 inverse_mass(1.0 / params.m, 1.0 / params.m, 1.0 / (params.J + params.Jr + 2.0 * params.Jw));
    const Matrix23 a_minv = a_group * inverse_mass.asDiagonal();
    const Eigen::Matrix2d schur = a_minv * a_group.transpose();
    state->qd.head<3>() -= a_minv.transpose() * schur.ldlt().solve(residual);
  } else {
    Matrix26 a = Matrix26::Zero();
    a.leftCols<3>() = a_group;
    const Eigen::LDLT<Matrix6> mass = MassMatrix(params).ldlt();
    const Eigen::Matrix<double, 6, 2> minv_at = mass.solve(a.transpose());
    const Eigen::Matrix2d schur = a * minv_at;
    state->qd -= minv_at * schur.ldlt().solve(residual);
  }
  return state->qd.allFinite() ? Status::kOk : Status::kSingularConfiguration;
}

}  // namespace csb::snakeboard
