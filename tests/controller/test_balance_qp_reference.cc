// The balance QP against an independent reference: Ceres' bounded least-squares solver on the residuals of
// paper eq. 15, written here from the physics (not from BalanceQpBuilder's H and g).
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "balance_qp_instances.h"
#include "csb/qp/active_set_qp.h"
#include "csb/qp/balance_qp_builder.h"

namespace csb::qp {
namespace {

constexpr int kNumResiduals = 6 + 2 + kNumMotors + kNumContactForces + kNumEdgeWeights + kNumMotors;
using ResidualMatrix = Eigen::Matrix<double, kNumResiduals, kNumBalanceVariables>;
using ResidualVector = Eigen::Matrix<double, kNumResiduals, 1>;
using Variables = Eigen::Matrix<double, kNumBalanceVariables, 1>;

// The weighted residuals r = M x - b of eq. 15 (with the builder's extra force-norm and regularisation terms):
// cost = |r|^2.
struct LinearResiduals {
  ResidualMatrix M = ResidualMatrix::Zero();
  ResidualVector b = ResidualVector::Zero();
};

LinearResiduals ResidualsFromPhysics(const BalanceQpInput& in, const BalanceQpWeights& w) {
  // Contact force from the edge weights, f_i = sum_j rho_ij R_i (mu cos(j pi/2), mu sin(j pi/2), 1).
  Eigen::Matrix<double, kNumContactForces, kNumEdgeWeights> E = decltype(E)::Zero();
  for (int i = 0; i < kNumContactPoints; ++i) {
    const double mu = in.friction_coefficient[i];
    const Eigen::Vector3d local[4] = {{mu, 0, 1}, {0, mu, 1}, {-mu, 0, 1}, {0, -mu, 1}};
    for (int j = 0; j < 4; ++j) E.block<3, 1>(3 * i, 4 * i + j) = in.contact_rotation[i] * local[j];
  }
  LinearResiduals r;
  int row = 0;
  for (int k = 0; k < 6; ++k, ++row) {  // wrench error
    r.M.block<1, kNumEdgeWeights>(row, 0) = std::sqrt(w.wrench[k]) * in.grasp_map.row(k) * E;
    r.b[row] = std::sqrt(w.wrench[k]) * in.desired_wrench[k];
  }
  const int hip_yaw[2] = {kLeftHipYawMotor, kRightHipYawMotor};
  for (int side = 0; side < 2; ++side, ++row) {  // hip-yaw torque tracking, eq. 16
    r.M(row, kNumEdgeWeights + hip_yaw[side]) = std::sqrt(w.hip_yaw_torque);
    r.b[row] = std::sqrt(w.hip_yaw_torque) * in.desired_hip_yaw_torque[side];
  }
  for (int k = 0; k < kNumMotors; ++k, ++row) {  // quasi-static consistency tau + Jc^T f = h
    const double s = std::sqrt(w.quasi_static[k]);
    r.M.block<1, kNumEdgeWeights>(row, 0) = s * in.contact_jacobian_transpose.row(k) * E;
    r.M(row, kNumEdgeWeights + k) = s;
    r.b[row] = s * in.quasi_static_offset[k];
  }
  r.M.block<kNumContactForces, kNumEdgeWeights>(row, 0) = std::sqrt(w.force_norm) * E;
  row += kNumContactForces;
  for (int k = 0; k < kNumEdgeWeights; ++k, ++row) r.M(row, k) = std::sqrt(w.edge_regularisation);
  for (int k = 0; k < kNumMotors; ++k, ++row) r.M(row, kNumEdgeWeights + k) = std::sqrt(w.torque_regularisation);
  return r;
}

class LinearCost : public ceres::SizedCostFunction<kNumResiduals, kNumBalanceVariables> {
 public:
  explicit LinearCost(const LinearResiduals& r) : r_(r) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::Map<const Variables> x(parameters[0]);
    Eigen::Map<ResidualVector> r(residuals);
    r = r_.M * x - r_.b;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, kNumResiduals, kNumBalanceVariables, Eigen::RowMajor>> jacobian(jacobians[0]);
      jacobian = r_.M;
    }
    return true;
  }

 private:
  LinearResiduals r_;
};

// Ceres' bounded Levenberg-Marquardt from `start`.
Variables SolveWithCeres(const BalanceQpInput& in, const LinearResiduals& r, const Variables& start) {
  Variables x = start;
  ceres::Problem problem;
  problem.AddResidualBlock(new LinearCost(r), nullptr, x.data());
  for (int k = 0; k < kNumEdgeWeights; ++k) problem.SetParameterLowerBound(x.data(), k, 0.0);
  for (int k = 0; k < kNumMotors; ++k) {
    problem.SetParameterLowerBound(x.data(), kNumEdgeWeights + k, -in.torque_limit[k]);
    problem.SetParameterUpperBound(x.data(), kNumEdgeWeights + k, in.torque_limit[k]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-20;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return x;
}

Variables InteriorStart() {
  Variables x = Variables::Zero();
  x.head<kNumEdgeWeights>().setConstant(10.0);
  return x;
}

double Cost(const LinearResiduals& r, const Variables& x) { return (r.M * x - r.b).squaredNorm(); }

double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& reference) {
  return (a - reference).lpNorm<Eigen::Infinity>() / (1.0 + reference.lpNorm<Eigen::Infinity>());
}

// Ceres' projected trust-region steps stall on the active bounds of this problem: from a cold start it stops
// with a tiny trust region at a cost up to twice the optimum, and from a start perturbed off the optimum it does
// not return to it to 1e-6. So the reference is used two ways: from a cold start Ceres must never find a lower
// cost than the QP, and started at the QP's solution it must find no descent and stay there. Optimality itself
// is certified by the KKT tests (test_active_set_qp.cc).
TEST(BalanceQpReference, CeresFindsNoBetterPointOnRandomContactGeometries) {
  std::mt19937 rng(1234);
  const BalanceQpWeights weights = testing::TeachingWeights();
  const BalanceQpBuilder builder(weights);
  ActiveSetQp solver(kNumBalanceVariables, kNumBalanceGeneralRows);
  testing::RandomBalanceOptions options;
  options.lifted_contacts = false;       // Ceres bounds need lower < upper
  options.normal_force_limits = false;   // Ceres has bounds only; the rows are then 0 <= sum rho, redundant
  BalanceQp qp;
  Variables x;
  double worst_cost_excess = -1.0, worst_stay = 0.0, worst_cost_model = 0.0;
  int active_torque_limits = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const BalanceQpInput in = testing::RandomBalanceInput(&rng, options);
    builder.Build(in, &qp);
    ASSERT_EQ(solver.Solve(qp.hessian, qp.gradient, qp.rows, qp.row_lower, qp.row_upper, qp.lower, qp.upper, x),
              QpStatus::kSolved);
    const LinearResiduals r = ResidualsFromPhysics(in, weights);
    const double cost = Cost(r, x);

    // The builder's quadratic is the physics cost.
    const double model_error = std::abs(0.5 * x.dot(qp.hessian * x) + qp.gradient.dot(x) + qp.constant - cost);
    worst_cost_model = std::max(worst_cost_model, model_error / (1.0 + cost));
    ASSERT_LT(model_error, 1e-9 * (1.0 + cost)) << "trial " << trial;

    const double excess = (cost - Cost(r, SolveWithCeres(in, r, InteriorStart()))) / (1.0 + cost);
    worst_cost_excess = std::max(worst_cost_excess, excess);
    EXPECT_LT(excess, 1e-12) << "trial " << trial;

    const Variables polished = SolveWithCeres(in, r, x);
    const ContactForceVector f = qp.edges * x.head<kNumEdgeWeights>();
    const ContactForceVector f_polished = qp.edges * polished.head<kNumEdgeWeights>();
    const double stay = std::max(RelativeDifference(f, f_polished),
                                 RelativeDifference(x.tail<kNumMotors>(), polished.tail<kNumMotors>()));
    worst_stay = std::max(worst_stay, stay);
    EXPECT_LT(stay, 1e-6) << "trial " << trial;
    EXPECT_GE(Cost(r, polished), cost * (1.0 - 1e-12)) << "trial " << trial;
    active_torque_limits += (x.tail<kNumMotors>().cwiseAbs() - in.torque_limit).maxCoeff() > -1e-9;
  }
  EXPECT_GT(active_torque_limits, 50);  // the torque limits do bind in this set
  RecordProperty("worst_cost_excess_over_ceres", std::to_string(worst_cost_excess));
  RecordProperty("worst_move_by_ceres", std::to_string(worst_stay));
  std::printf("QP cost - Ceres cold cost, worst (relative): %.3g\n", worst_cost_excess);
  std::printf("largest relative move of forces/torques when Ceres restarts at the QP optimum: %.3g\n", worst_stay);
  std::printf("largest relative error of the builder's quadratic vs the physics cost: %.3g\n", worst_cost_model);
}

}  // namespace
}  // namespace csb::qp
