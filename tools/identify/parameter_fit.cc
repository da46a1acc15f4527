#include "parameter_fit.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <ceres/ceres.h>

namespace csb::identify {
namespace {

using snakeboard::Parameters;
constexpr int kFree = 4;  // log J, log Jr, log Jw, log l

Parameters FromLog(const Parameters& base, const double* x) {
  Parameters p = base;
  p.J = std::exp(x[0]);
  p.Jr = std::exp(x[1]);
  p.Jw = std::exp(x[2]);
  p.l = std::exp(x[3]);
  return p;
}

std::array<double, kFree> ToLog(const Parameters& p) {
  return {std::log(p.J), std::log(p.Jr), std::log(p.Jw), std::log(p.l)};
}

// The weighted prediction errors of one window as a function of the four log-parameters and the window's start
// corrections (heading offset, momentum).
class WindowCost {
 public:
  WindowCost(const Parameters& base, const BoardTrajectory& trajectory, const ShapeTrack& shape,
             const Window& window, const FitOptions& options)
      : base_(base), trajectory_(trajectory), shape_(shape), window_(window), options_(options) {}

  bool operator()(const double* x, const double* start, double* residuals) const {
    std::vector<double> errors;
    errors.reserve(ErrorCount(window_, options_.prediction));
    const auto status = PredictWindow(FromLog(base_, x), trajectory_, shape_, window_, options_.prediction,
                                      WindowStart{start[0], start[1]}, &errors);
    if (status != snakeboard::Status::kOk) return false;  // Ceres rejects the step
    for (size_t i = 0; i < errors.size(); ++i) {
      residuals[i] = errors[i] / (i % 3 == 2 ? options_.heading_sigma : options_.velocity_sigma);
    }
    return true;
  }

 private:
  Parameters base_;
  const BoardTrajectory& trajectory_;
  const ShapeTrack& shape_;
  Window window_;
  const FitOptions& options_;
};

// Weak Gaussian prior in log space: keeps directions the log does not excite near the defaults.
struct LogPrior {
  std::array<double, kFree> centre;
  double sigma;
  template <typename T>
  bool operator()(const T* x, T* residuals) const {
    for (int i = 0; i < kFree; ++i) residuals[i] = (x[i] - centre[i]) / sigma;
    return true;
  }
};

class ProgressPrinter : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    std::fprintf(stderr, "identify: iteration %2d  cost %.6g  step %s\n", s.iteration, s.cost,
                 s.step_is_successful ? "accepted" : "rejected");
    return ceres::SOLVER_CONTINUE;
  }
};

std::array<double, kFree> RelativeStd(ceres::Problem* problem, double* x, double cost, int residuals,
                                      int unknowns) {
  std::array<double, kFree> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  ceres::Covariance::Options covariance_options;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  if (!covariance.Compute(blocks, problem)) return out;
  double c[kFree * kFree];
  covariance.GetCovarianceBlock(x, x, c);
  // The weights are nominal: scale by the residual variance actually found (log-space std = relative std).
  const double scale = residuals > unknowns ? 2.0 * cost / (residuals - unknowns) : 1.0;
  for (int i = 0; i < kFree; ++i) out[i] = std::sqrt(c[i * kFree + i] * scale);
  return out;
}

}  // namespace

PredictionError EvaluatePrediction(const Parameters& params, const BoardTrajectory& trajectory,
                                   const ShapeTrack& shape, const std::vector<Window>& windows,
                                   const PredictionSettings& settings) {
  PredictionError out;
  double sum_v = 0, sum_h = 0;
  int n = 0;
  for (const Window& w : windows) {
    ++out.windows;
    std::vector<double> e;
    if (PredictWindow(params, trajectory, shape, w, settings, WindowStart{}, &e) != snakeboard::Status::kOk) {
      ++out.failed_windows;
      continue;
    }
    for (size_t i = 0; i + 2 < e.size(); i += 3, ++n) {
      sum_v += e[i] * e[i] + e[i + 1] * e[i + 1];
      sum_h += e[i + 2] * e[i + 2];
    }
  }
  if (n > 0) {
    out.rms_velocity = std::sqrt(sum_v / n);
    out.rms_heading = std::sqrt(sum_h / n);
  }
  return out;
}

FitResult FitParameters(const BoardTrajectory& trajectory, const FitOptions& options) {
  FitResult r;
  r.initial = r.defaults;
  const double scale = options.mass / r.defaults.m;  // same ratios, so the same prediction as the defaults
  r.initial.m = options.mass;
  r.initial.J *= scale, r.initial.Jr *= scale, r.initial.Jw *= scale;
  r.initial.rolling_resistance = options.rolling_resistance;
  r.initial.rolling_damping = options.rolling_damping;

  r.fit_from = options.skip_s;
  r.test_to = trajectory.duration();
  r.fit_to = r.fit_from + (r.test_to - r.fit_from) * (1.0 - options.holdout_fraction);
  const std::vector<Window> fit_windows = MakeWindows(r.fit_from, r.fit_to, options.window_s);
  const std::vector<Window> test_windows = MakeWindows(r.fit_to, r.test_to, options.window_s);
  if (fit_windows.empty() || (options.holdout_fraction > 0 && test_windows.empty())) {
    r.error = "the log's " + std::to_string(trajectory.duration()) + " s are too short for " +
              std::to_string(options.window_s) + " s windows in both the fitting and the held-out part";
    return r;
  }
  const ShapeTrack shape(trajectory, options.accel_half_width);
  r.fit_before = EvaluatePrediction(r.initial, trajectory, shape, fit_windows, options.prediction);
  r.test_before = EvaluatePrediction(r.initial, trajectory, shape, test_windows, options.prediction);

  std::array<double, kFree> x = ToLog(r.initial);
  std::vector<std::array<double, 2>> starts(fit_windows.size(), {0.0, 0.0});
  ceres::Problem problem;
  int residuals = 0;
  for (size_t i = 0; i < fit_windows.size(); ++i) {
    const int n = ErrorCount(fit_windows[i], options.prediction);
    residuals += n;
    problem.AddResidualBlock(
        new ceres::NumericDiffCostFunction<WindowCost, ceres::CENTRAL, ceres::DYNAMIC, kFree, 2>(
            new WindowCost(r.initial, trajectory, shape, fit_windows[i], options), ceres::TAKE_OWNERSHIP, n),
        nullptr, x.data(), starts[i].data());
  }
  if (options.prior_sigma > 0) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LogPrior, kFree, kFree>(
                                 new LogPrior{ToLog(r.initial), options.prior_sigma}),
                             nullptr, x.data());
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = options.threads;
  solver.logging_type = ceres::SILENT;
  ProgressPrinter printer;
  if (options.progress) solver.callbacks.push_back(&printer);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;
  r.solver_report = summary.BriefReport();
  if (!summary.IsSolutionUsable()) {
    r.error = "the fit did not converge: " + r.solver_report;
    return r;
  }
  r.fitted = FromLog(r.initial, x.data());
  r.relative_std = RelativeStd(&problem, x.data(), summary.final_cost, residuals,
                               kFree + 2 * static_cast<int>(starts.size()));
  r.fit_after = EvaluatePrediction(r.fitted, trajectory, shape, fit_windows, options.prediction);
  r.test_after = EvaluatePrediction(r.fitted, trajectory, shape, test_windows, options.prediction);
  return r;
}

}  // namespace csb::identify
