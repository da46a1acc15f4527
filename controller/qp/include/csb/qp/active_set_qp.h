// Dense dual active-set solver (Goldfarb-Idnani) for small strictly convex QPs with bounds and general
// inequalities, meant for the 2 kHz balance controller:
//
//   min_x  1/2 x^T H x + g^T x   s.t.   lb <= x <= ub,   lbA <= A x <= ubA.
//
// All storage is sized in the constructor: Solve() does not allocate when x is an Eigen vector of size n and the
// inputs are column-major Eigen objects (a row-major or non-contiguous argument makes Eigen::Ref copy it).
// The dual method starts from the unconstrained minimum and adds violated constraints one at a time, so the
// iterate is optimal for the constraints added so far and becomes primal feasible only on convergence.
// Warm start: the active set of the previous solution is factorised in one go and pruned to a dual-feasible
// set, and the dual method continues from its minimum; on consecutive control ticks few or no steps remain.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "csb/qp/qp_status.h"

namespace csb::qp {

struct ActiveSetQpOptions {
  // Bound on active-set changes (adds plus drops) per Solve; hitting it returns kIterationLimit.
  int max_iterations = 200;
  // A constraint counts as violated when its slack, divided by the norm of its row, is below
  // -feasibility_tolerance * (1 + |bound| / row norm). Must be > 0 (equality rows lb == ub rely on it).
  double feasibility_tolerance = 1e-9;
  // Start from the previous solution's active set (see above).
  bool warm_start = true;
};

class ActiveSetQp {
 public:
  using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;
  using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

  // Sizes the solver for n variables and m general rows (m may be 0). Throws std::invalid_argument on n <= 0,
  // m < 0 or bad options: a configuration error, raised before anything runs.
  ActiveSetQp(int num_variables, int num_general_constraints, const ActiveSetQpOptions& options = {});

  // Solves the QP. H: n x n, only its lower triangle is read. g: n. A: m x n (0 x n or 0 x 0 when m = 0).
  // lbA, ubA: m; lb, ub: n; +-infinity marks a missing bound, lb == ub an equality.
  // Result in x (size n):
  //   kSolved:         the optimum.
  //   kIterationLimit: the last iterate clipped to [lb, ub]: inside the bounds, optimal for the constraints
  //                    added so far, general rows possibly violated by max_violation().
  //   other statuses:  x is not written (the caller keeps its previous value); never a NaN.
  QpStatus Solve(const MatrixRef& H, const VectorRef& g, const MatrixRef& A, const VectorRef& lbA,
                 const VectorRef& ubA, const VectorRef& lb, const VectorRef& ub, Eigen::Ref<Eigen::VectorXd> x);
  // Same, for a dynamic vector: resized to n when needed (that first resize allocates).
  QpStatus Solve(const MatrixRef& H, const VectorRef& g, const MatrixRef& A, const VectorRef& lbA,
                 const VectorRef& ubA, const VectorRef& lb, const VectorRef& ub, Eigen::VectorXd* x);

  // Forgets the previous active set: the next Solve is a cold start.
  void ResetWarmStart() { num_warm_ = 0; }

  int num_variables() const { return n_; }
  int num_general_constraints() const { return m_; }
  const ActiveSetQpOptions& options() const { return options_; }

  // Figures of the last Solve.
  QpStatus status() const { return status_; }
  // Steps of the dual method (each adds or drops one row); the one-go factorisation of a warm start is not counted.
  int iterations() const { return iterations_; }
  int warm_start_size() const { return warm_start_size_; }  // rows kept from the previous active set
  int num_active() const { return num_active_; }
  // Largest constraint violation of the returned x (0 when solved to tolerance), in the units of the rows.
  double max_violation() const { return max_violation_; }
  // Lagrange multipliers after kSolved, such that H x + g = bound_multipliers + A^T general_multipliers:
  // > 0 on an active lower bound, < 0 on an active upper bound, 0 on an inactive constraint.
  const Eigen::VectorXd& bound_multipliers() const { return bound_multipliers_; }
  const Eigen::VectorXd& general_multipliers() const { return general_multipliers_; }

 private:
  // The problem data of one Solve, passed to the helpers by reference.
  struct Problem {
    const MatrixRef& A;
    const VectorRef& lbA;
    const VectorRef& ubA;
    const VectorRef& lb;
    const VectorRef& ub;
  };

  QpStatus CheckInput(const MatrixRef& H, const VectorRef& g, const Problem& p) const;
  bool FactorHessian(const MatrixRef& H);
  void SetUnconstrainedMinimum(const VectorRef& g);
  QpStatus Iterate(const Problem& p);
  void StartFromWarmSet(const Problem& p);
  void SolveWorkingSetMultipliers(const Problem& p);
  double Bound(const Problem& p, int c) const;
  void PrepareThresholds(const Problem& p);
  // Index of the most violated inactive constraint, or -1 when x is feasible.
  int MostViolated(const Problem& p);
  double Slack(const Problem& p, int c) const;
  void ComputeNormalInJ(const Problem& p, int c);  // d = J^T n_c
  // d = J^T n_c, z = J2 d2, r = R^-1 d1; returns |d2|, the length of the primal step direction in J space.
  double ComputeDirections(const Problem& p, int c, double* d_norm);
  void AddConstraint(int c);
  void DropConstraint(int position);
  void RecordMultipliers();
  double MaxViolation(const Problem& p) const;

  int n_ = 0;
  int m_ = 0;
  ActiveSetQpOptions options_;

  Eigen::MatrixXd L_;  // Cholesky factor of H
  Eigen::MatrixXd J_;  // L^-T Q: columns 0..q-1 span the active normals, q..n-1 their H-orthogonal complement
  Eigen::MatrixXd R_;  // upper triangular q x q: J^T N = [R; 0] for the active normals N
  Eigen::VectorXd x_, d_, z_, r_, u_;
  Eigen::VectorXd general_row_norm_, inverse_row_norm_, row_values_;
  Eigen::VectorXd threshold_;  // per constraint index
  std::vector<int> active_;       // constraint index of each active position
  std::vector<char> is_active_;   // per constraint index
  std::vector<int> warm_active_;  // active set of the last solved problem
  int num_warm_ = 0;
  int num_active_ = 0;

  QpStatus status_ = QpStatus::kInvalidInput;
  int iterations_ = 0;
  int warm_start_size_ = 0;
  double max_violation_ = 0.0;
  Eigen::VectorXd bound_multipliers_;
  Eigen::VectorXd general_multipliers_;
};

}  // namespace csb::qp
