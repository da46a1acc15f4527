#include "csb/qp/active_set_qp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "balance_qp_instances.h"
#include "csb/qp/balance_qp_builder.h"
#include "kkt_check.h"

namespace csb::qp {
namespace {

using testing::CheckKkt;
using testing::KktResiduals;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kKktTolerance = 1e-8;

// A dense QP held in dynamic matrices, as a test writes it.
struct DenseQp {
  Eigen::MatrixXd H, A;
  Eigen::VectorXd g, lbA, ubA, lb, ub;

  DenseQp(int n, int m)
      : H(Eigen::MatrixXd::Identity(n, n)), A(Eigen::MatrixXd::Zero(m, n)), g(Eigen::VectorXd::Zero(n)),
        lbA(Eigen::VectorXd::Constant(m, -kInf)), ubA(Eigen::VectorXd::Constant(m, kInf)),
        lb(Eigen::VectorXd::Constant(n, -kInf)), ub(Eigen::VectorXd::Constant(n, kInf)) {}

  QpStatus SolveWith(ActiveSetQp* qp, Eigen::VectorXd* x) const { return qp->Solve(H, g, A, lbA, ubA, lb, ub, x); }
  KktResiduals Kkt(const ActiveSetQp& qp, const Eigen::VectorXd& x) const {
    return CheckKkt(H, g, A, lbA, ubA, lb, ub, x, qp.bound_multipliers(), qp.general_multipliers());
  }
  double Cost(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + g.dot(x); }
};

DenseQp FromBalance(const BalanceQp& b) {
  DenseQp qp(kNumBalanceVariables, kNumBalanceGeneralRows);
  qp.H = b.hessian;
  qp.g = b.gradient;
  qp.A = b.rows;
  qp.lbA = b.row_lower;
  qp.ubA = b.row_upper;
  qp.lb = b.lower;
  qp.ub = b.upper;
  return qp;
}

// A random strictly convex QP with a feasible box around a random point and general rows through it.
DenseQp RandomDenseQp(std::mt19937* rng, int n, int m, Eigen::VectorXd* feasible_point = nullptr) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DenseQp qp(n, m);
  Eigen::MatrixXd M(n + 3, n);
  for (int i = 0; i < M.size(); ++i) M.data()[i] = u(*rng);
  qp.H = M.transpose() * M + 1e-2 * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd interior(n);
  for (int j = 0; j < n; ++j) {
    interior[j] = u(*rng);
    qp.g[j] = 5.0 * u(*rng);
    if (u(*rng) > -0.4) qp.lb[j] = interior[j] - 0.5 - u(*rng) * 0.4;
    if (u(*rng) > -0.4) qp.ub[j] = interior[j] + 0.5 + u(*rng) * 0.4;
  }
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) qp.A(i, j) = u(*rng);
    const double at_interior = qp.A.row(i).dot(interior);
    if (u(*rng) > -0.3) qp.lbA[i] = at_interior - 0.3 - 0.2 * u(*rng);
    if (u(*rng) > -0.3) qp.ubA[i] = at_interior + 0.3 + 0.2 * u(*rng);
  }
  if (feasible_point != nullptr) *feasible_point = interior;
  return qp;
}

TEST(ActiveSetQp, UpperBoundActiveWithExpectedMultiplier) {
  // min 1/2 (x - 3)^2 with x <= 1: x = 1, and the bound pushes back with H x + g = 1 - 3 = -2.
  DenseQp qp(1, 0);
  qp.g << -3.0;
  qp.ub << 1.0;
  ActiveSetQp solver(1, 0);
  Eigen::VectorXd x;
  ASSERT_EQ(qp.SolveWith(&solver, &x), QpStatus::kSolved);
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(solver.bound_multipliers()[0], -2.0, 1e-12);
  EXPECT_EQ(solver.num_active(), 1);
}

TEST(ActiveSetQp, GeneralRowProjectsOntoHalfPlane) {
  // min 1/2 |x - (2, 2)|^2 with x1 + x2 <= 2: the projection (1, 1), multiplier -1 on the upper side.
  DenseQp qp(2, 1);
  qp.g << -2.0, -2.0;
  qp.A << 1.0, 1.0;
  qp.ubA << 2.0;
  ActiveSetQp solver(2, 1);
  Eigen::VectorXd x;
  ASSERT_EQ(qp.SolveWith(&solver, &x), QpStatus::kSolved);
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(x[1], 1.0, 1e-12);
  EXPECT_NEAR(solver.general_multipliers()[0], -1.0, 1e-12);
}

TEST(ActiveSetQp, RandomDenseProblemsSatisfyKkt) {
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 2 + trial % 25;
    const int m = trial % 9;
    const DenseQp qp = RandomDenseQp(&rng, n, m);
    ActiveSetQp solver(n, m);
    Eigen::VectorXd x;
    ASSERT_EQ(qp.SolveWith(&solver, &x), QpStatus::kSolved) << "trial " << trial;
    const KktResiduals k = qp.Kkt(solver, x);
    worst = std::max(worst, k.Max());
    ASSERT_LT(k.Max(), kKktTolerance) << "trial " << trial << " stationarity " << k.stationarity << " primal "
                                      << k.primal << " dual " << k.dual << " compl " << k.complementarity;
  }
  RecordProperty("worst_kkt_residual", std::to_string(worst));
}

TEST(ActiveSetQp, RandomBalanceProblemsSatisfyKkt) {
  std::mt19937 rng(11);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  ActiveSetQp solver(kNumBalanceVariables, kNumBalanceGeneralRows);
  BalanceQp balance;
  Eigen::VectorXd x;
  double worst = 0.0;
  int with_active_rows = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    builder.Build(testing::RandomBalanceInput(&rng), &balance);
    const DenseQp qp = FromBalance(balance);
    ASSERT_EQ(qp.SolveWith(&solver, &x), QpStatus::kSolved) << "trial " << trial;
    const KktResiduals k = qp.Kkt(solver, x);
    worst = std::max(worst, k.Max());
    with_active_rows += solver.general_multipliers().cwiseAbs().maxCoeff() > 0.0;
    ASSERT_LT(k.Max(), kKktTolerance) << "trial " << trial << " stationarity " << k.stationarity << " primal "
                                      << k.primal << " dual " << k.dual << " compl " << k.complementarity;
  }
  // The instances must exercise the normal-force rows, not only the bounds.
  EXPECT_GT(with_active_rows, 500);
  RecordProperty("worst_kkt_residual", std::to_string(worst));
}

TEST(ActiveSetQp, ContradictoryBoxIsInfeasibleAndLeavesXUntouched) {
  DenseQp qp(3, 0);
  qp.lb << 0.0, 2.0, 0.0;
  qp.ub << 1.0, 1.0, 1.0;
  ActiveSetQp solver(3, 0);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 0.25);
  EXPECT_EQ(qp.SolveWith(&solver, &x), QpStatus::kInfeasible);
  EXPECT_EQ(x, Eigen::VectorXd::Constant(3, 0.25));
}

TEST(ActiveSetQp, RowsContradictingBoundsAreInfeasible) {
  // x1 + x2 >= 3 cannot hold with x <= 1.
  DenseQp qp(2, 1);
  qp.ub << 1.0, 1.0;
  qp.A << 1.0, 1.0;
  qp.lbA << 3.0;
  ActiveSetQp solver(2, 1);
  Eigen::VectorXd x;
  EXPECT_EQ(qp.SolveWith(&solver, &x), QpStatus::kInfeasible);
}

TEST(ActiveSetQp, ParallelRowsContradictingEachOtherAreInfeasible) {
  // x1 + x2 >= 2 and 2 x1 + 2 x2 <= 2.
  DenseQp qp(3, 2);
  qp.A << 1.0, 1.0, 0.0, 2.0, 2.0, 0.0;
  qp.lbA << 2.0, -kInf;
  qp.ubA << kInf, 2.0;
  ActiveSetQp solver(3, 2);
  Eigen::VectorXd x;
  EXPECT_EQ(qp.SolveWith(&solver, &x), QpStatus::kInfeasible);
}

TEST(ActiveSetQp, BalanceWithUnreachableNormalForceIsInfeasible) {
  std::mt19937 rng(3);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  BalanceQp balance;
  builder.Build(testing::RandomBalanceInput(&rng), &balance);
  DenseQp qp = FromBalance(balance);
  // Every contact's edge weights are bounded to 0 while the row asks for 10 N.
  qp.ub.head<kNumEdgeWeights>().setZero();
  qp.lbA.setConstant(10.0);
  qp.ubA.setConstant(kInf);
  ActiveSetQp solver(kNumBalanceVariables, kNumBalanceGeneralRows);
  Eigen::VectorXd x;
  EXPECT_EQ(qp.SolveWith(&solver, &x), QpStatus::kInfeasible);
}

TEST(ActiveSetQp, DuplicateAndRedundantRowsStillGiveTheOptimum) {
  // min 1/2 |x - c|^2, c below the box: x = 0 at the lower bounds, with the same face repeated as two equal
  // rows and as a row that copies a bound; and the sum row x1 + x2 + x3 >= 0 also active at the vertex.
  DenseQp qp(3, 4);
  qp.g << 1.0, 2.0, 3.0;
  qp.lb.setZero();
  qp.A << 1.0, 0.0, 0.0,  //
      1.0, 0.0, 0.0,      //
      0.0, 1.0, 0.0,      //
      1.0, 1.0, 1.0;
  qp.lbA.setZero();
  ActiveSetQp solver(3, 4);
  Eigen::VectorXd x;
  ASSERT_EQ(qp.SolveWith(&solver, &x), QpStatus::kSolved);
  EXPECT_NEAR(x.norm(), 0.0, 1e-12);
  const KktResiduals k = qp.Kkt(solver, x);
  EXPECT_LT(k.Max(), kKktTolerance);
}

TEST(ActiveSetQp, EqualityRowsAndFixedVariablesAreHonoured) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd p;
    DenseQp qp = RandomDenseQp(&rng, 8, 3, &p);
    // Fix two variables and one row at values of a feasible point (moved to 0 for the first variable).
    qp.lb[2] = qp.ub[2] = 0.0;
    qp.A.col(2).setZero();
    qp.lb[5] = qp.ub[5] = p[5];
    qp.lbA[1] = qp.ubA[1] = qp.A.row(1).dot(p);
    ActiveSetQp solver(8, 3);
    Eigen::VectorXd x;
    ASSERT_EQ(qp.SolveWith(&solver, &x), QpStatus::kSolved) << "trial " << trial;
    EXPECT_NEAR(x[2], 0.0, 1e-9);
    EXPECT_NEAR(x[5], p[5], 1e-9);
    EXPECT_NEAR(qp.A.row(1).dot(x), qp.lbA[1], 1e-9);
    EXPECT_LT(qp.Kkt(solver, x).Max(), kKktTolerance) << "trial " << trial;
  }
}

TEST(ActiveSetQp, LiftedContactCarriesExactlyZeroForce) {
  std::mt19937 rng(17);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  BalanceQpInput input = testing::RandomBalanceInput(&rng);
  input.in_contact = {true, false, true, false};  // both heels lifted
  BalanceQp balance;
  builder.Build(input, &balance);
  ActiveSetQp solver(kNumBalanceVariables, kNumBalanceGeneralRows);
  Eigen::VectorXd x;
  ASSERT_EQ(FromBalance(balance).SolveWith(&solver, &x), QpStatus::kSolved);
  const ContactForceVector f = BalanceQpBuilder::ContactForces(balance, x);
  EXPECT_EQ(f.segment<3>(3 * kLeftHeelPoint).norm(), 0.0);
  EXPECT_EQ(f.segment<3>(3 * kRightHeelPoint).norm(), 0.0);
  EXPECT_GT(f[3 * kLeftToePoint + 2] + f[3 * kRightToePoint + 2], 100.0);  // the toes carry the weight
}

class InvalidInputTest : public ::testing::Test {
 protected:
  void ExpectRejected(const DenseQp& qp) {
    Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 0.5);
    EXPECT_EQ(qp.SolveWith(&solver_, &x), QpStatus::kInvalidInput);
    EXPECT_EQ(x, Eigen::VectorXd::Constant(4, 0.5));  // untouched, never NaN
    // The solver stays usable.
    EXPECT_EQ(valid_.SolveWith(&solver_, &x), QpStatus::kSolved);
    EXPECT_TRUE(x.allFinite());
  }
  DenseQp Valid() const { return valid_; }

  ActiveSetQp solver_{4, 2};
  DenseQp valid_{4, 2};
};

TEST_F(InvalidInputTest, NanInHessian) {
  DenseQp qp = Valid();
  qp.H(2, 1) = kNan;
  ExpectRejected(qp);
}

TEST_F(InvalidInputTest, NanInGradient) {
  DenseQp qp = Valid();
  qp.g[3] = kNan;
  ExpectRejected(qp);
}

TEST_F(InvalidInputTest, InfinityInRows) {
  DenseQp qp = Valid();
  qp.A(1, 0) = kInf;
  ExpectRejected(qp);
}

TEST_F(InvalidInputTest, NanBound) {
  DenseQp qp = Valid();
  qp.lb[0] = kNan;
  ExpectRejected(qp);
}

TEST_F(InvalidInputTest, InfiniteLowerBoundFromAbove) {
  DenseQp qp = Valid();
  qp.lbA[1] = kInf;
  ExpectRejected(qp);
}

TEST_F(InvalidInputTest, WrongSizes) {
  DenseQp qp = Valid();
  qp.g = Eigen::VectorXd::Zero(3);
  ExpectRejected(qp);
}

TEST(ActiveSetQp, NanDesiredWrenchIsRejectedNotPropagated) {
  std::mt19937 rng(23);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  BalanceQpInput input = testing::RandomBalanceInput(&rng);
  input.desired_wrench[2] = kNan;
  BalanceQp balance;
  builder.Build(input, &balance);
  ActiveSetQp solver(kNumBalanceVariables, kNumBalanceGeneralRows);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNumBalanceVariables);
  EXPECT_EQ(FromBalance(balance).SolveWith(&solver, &x), QpStatus::kInvalidInput);
  EXPECT_TRUE(x.allFinite());
}

TEST(ActiveSetQp, IndefiniteHessianIsReported) {
  DenseQp qp(2, 0);
  qp.H << 1.0, 0.0, 0.0, -1.0;
  ActiveSetQp solver(2, 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  EXPECT_EQ(qp.SolveWith(&solver, &x), QpStatus::kNotConvex);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(2));
}

TEST(ActiveSetQp, IterationLimitReturnsIterateInsideTheBounds) {
  std::mt19937 rng(29);
  const BalanceQpBuilder builder(testing::TeachingWeights());
  BalanceQp balance;
  ActiveSetQpOptions options;
  options.warm_start = false;
  ActiveSetQp full(kNumBalanceVariables, kNumBalanceGeneralRows, options);
  options.max_iterations = 3;
  ActiveSetQp limited(kNumBalanceVariables, kNumBalanceGeneralRows, options);
  int limited_count = 0;
  for (int trial = 0; trial < 200; ++trial) {
    builder.Build(testing::RandomBalanceInput(&rng), &balance);
    const DenseQp qp = FromBalance(balance);
    Eigen::VectorXd x_full, x_limited;
    ASSERT_EQ(qp.SolveWith(&full, &x_full), QpStatus::kSolved);
    const QpStatus status = qp.SolveWith(&limited, &x_limited);
    if (full.iterations() <= options.max_iterations) {
      EXPECT_EQ(status, QpStatus::kSolved);
      continue;
    }
    ++limited_count;
    ASSERT_EQ(status, QpStatus::kIterationLimit);
    EXPECT_EQ(limited.iterations(), options.max_iterations);
    ASSERT_TRUE(x_limited.allFinite());
    EXPECT_TRUE((x_limited.array() >= qp.lb.array()).all() && (x_limited.array() <= qp.ub.array()).all());
    EXPECT_TRUE(std::isfinite(limited.max_violation()));
  }
  EXPECT_GT(limited_count, 100);
}

TEST(ActiveSetQp, WarmStartGivesTheColdOptimumInFewerIterations) {
  const BalanceQpBuilder builder(testing::TeachingWeights());
  const testing::BalanceTrajectory trajectory(41);
  ActiveSetQp warm(kNumBalanceVariables, kNumBalanceGeneralRows);
  ActiveSetQpOptions cold_options;
  cold_options.warm_start = false;
  ActiveSetQp cold(kNumBalanceVariables, kNumBalanceGeneralRows, cold_options);
  BalanceQp balance;
  Eigen::VectorXd x_warm, x_cold;
  long warm_iterations = 0, cold_iterations = 0;
  double worst_difference = 0.0;
  for (int tick = 0; tick < 4000; ++tick) {
    builder.Build(trajectory.At(tick), &balance);
    const DenseQp qp = FromBalance(balance);
    ASSERT_EQ(qp.SolveWith(&warm, &x_warm), QpStatus::kSolved) << "tick " << tick;
    ASSERT_EQ(qp.SolveWith(&cold, &x_cold), QpStatus::kSolved) << "tick " << tick;
    worst_difference = std::max(worst_difference, (x_warm - x_cold).lpNorm<Eigen::Infinity>());
    warm_iterations += warm.iterations();
    cold_iterations += cold.iterations();
  }
  EXPECT_LT(worst_difference, 1e-6);
  EXPECT_LT(warm_iterations, cold_iterations);
  RecordProperty("warm_iterations", std::to_string(warm_iterations));
  RecordProperty("cold_iterations", std::to_string(cold_iterations));
}

TEST(ActiveSetQp, ConstructorRejectsBadConfiguration) {
  EXPECT_THROW(ActiveSetQp(0, 0), std::invalid_argument);
  EXPECT_THROW(ActiveSetQp(3, -1), std::invalid_argument);
  ActiveSetQpOptions options;
  options.feasibility_tolerance = 0.0;
  EXPECT_THROW(ActiveSetQp(3, 1, options), std::invalid_argument);
}

}  // namespace
}  // namespace csb::qp
