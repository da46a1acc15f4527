#include "coast_fit.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Dense>

#include <csb/snakeboard/parameters_yaml.h>
#include <csb/snakeboard/state.h>

namespace csb::identify {
namespace {

using snakeboard::kPhiB;
using snakeboard::kPhiF;
using snakeboard::kTheta;
using snakeboard::kX;
using snakeboard::kY;

constexpr double kMinCoastSeconds = 1.0;
constexpr int kMinSamples = 10;

// Speed along the board's heading, forward positive (as the scenario report's `speed`).
double AxialSpeed(const snakeboard::Vector6& q, const snakeboard::Vector6& qd) {
  return qd[kX] * std::cos(q[kTheta]) + qd[kY] * std::sin(q[kTheta]);
}

std::string Num(double v) {
  if (!std::isfinite(v)) return ".nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Fixed(double v, int decimals) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

CoastResult FitCoastDown(const BoardTrajectory& tr, const CoastOptions& o) {
  CoastResult r;
  const size_t n_all = tr.size();
  size_t first = 0;
  while (first < n_all && tr.t[first] < o.skip_s) ++first;
  if (first >= n_all) {
    r.error = "the log is " + Fixed(tr.duration(), 2) + " s long: nothing after the first " + Fixed(o.skip_s, 2) +
              " s (--skip) to fit";
    return r;
  }
  const double u_first = AxialSpeed(tr.q[first], tr.qd[first]);
  if (!(std::abs(u_first) >= o.min_speed)) {
    r.error = "not a coast-down: the board rolls at " + Fixed(u_first, 3) + " m/s along its heading at " +
              Fixed(tr.t[first], 2) + " s, below --min-speed " + Fixed(o.min_speed, 3) +
              " m/s (--skip gives the seconds from the log's start to the coast's)";
    return r;
  }
  r.direction = u_first > 0 ? 1.0 : -1.0;

  // Samples until the speed first drops below min_speed; the distance rolled by the trapezoidal rule.
  std::vector<double> t, u, s;
  double distance = 0.0;
  for (size_t k = first; k < n_all; ++k) {
    const double speed = r.direction * AxialSpeed(tr.q[k], tr.qd[k]);
    if (speed < o.min_speed || tr.t[k] > o.until_s) break;
    if (!t.empty()) distance += 0.5 * (speed + u.back()) * (tr.t[k] - t.back());
    t.push_back(tr.t[k]);
    u.push_back(speed);
    s.push_back(distance);
    r.pad_rate_mean_abs_b += std::abs(tr.qd[k][kPhiB]);
    r.pad_rate_mean_abs_f += std::abs(tr.qd[k][kPhiF]);
  }
  const int n = static_cast<int>(t.size());
  if (n < kMinSamples || t.back() - t.front() < kMinCoastSeconds) {
    r.error = "the board coasts for only " + Fixed(n > 0 ? t.back() - t.front() : 0.0, 2) + " s (" +
              std::to_string(n) + " samples) above " + Fixed(o.min_speed, 3) + " m/s after " + Fixed(o.skip_s, 2) +
              " s: at least " + Fixed(kMinCoastSeconds, 1) + " s are needed";
    return r;
  }
  r.samples = n;
  r.fit_from = t.front();
  r.fit_to = t.back();
  r.start_speed = u.front();
  r.end_speed = u.back();
  r.pad_rate_mean_abs_b /= n;
  r.pad_rate_mean_abs_f /= n;
  const size_t last = first + static_cast<size_t>(n) - 1;
  r.heading_change = tr.q[last][kTheta] - tr.q[first][kTheta];

  // u_k = u0 - c (t_k - t_0) - b s_k, least squares in (u0, c, b).
  const int p = o.fit_damping ? 3 : 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, p);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    a(k, 0) = 1.0;
    a(k, 1) = -(t[k] - t.front());
    if (o.fit_damping) a(k, 2) = -s[k];
    y[k] = u[k];
  }
  const Eigen::MatrixXd normal = a.transpose() * a;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  const Eigen::VectorXd x = ldlt.solve(a.transpose() * y);
  const Eigen::MatrixXd covariance_unit = ldlt.solve(Eigen::MatrixXd::Identity(p, p));
  if (ldlt.info() != Eigen::Success || !x.allFinite() || !covariance_unit.allFinite() ||
      !(covariance_unit.diagonal().minCoeff() > 0)) {
    r.error = "the coast-down does not determine the losses (the speed hardly changes: " + Fixed(r.start_speed, 3) +
              " -> " + Fixed(r.end_speed, 3) + " m/s)";
    return r;
  }
  const Eigen::VectorXd residual = a * x - y;
  const double rss = residual.squaredNorm();
  r.rms_speed_residual = std::sqrt(rss / n);
  const double sigma2 = n > p ? rss / (n - p) : 0.0;
  r.constant_deceleration = x[1];
  const double g_cos = o.g * std::cos(o.slope);
  r.rolling_resistance = (x[1] - o.g * std::sin(o.slope)) / g_cos;
  r.rolling_resistance_std = std::sqrt(sigma2 * covariance_unit(1, 1)) / g_cos;
  if (o.fit_damping) {
    r.rolling_damping = x[2];
    r.rolling_damping_std = std::sqrt(sigma2 * covariance_unit(2, 2));
  }
  return r;
}

std::string CoastYaml(const CoastResult& r, const CoastOptions& o, const std::string& log_path,
                      const std::string& channel, const std::optional<snakeboard::Parameters>& base) {
  std::ostringstream out;
  out << "# Board losses fitted by tools/identify --coast to a coast-down (the rider standing, no drive gait):\n"
         "# du/dt = -(g sin(slope) + g cos(slope) rolling_resistance + rolling_damping u). Load with\n"
         "# csb::snakeboard::LoadParametersYaml: the other parameters keep the reader's values.\n";
  if (base) {
    snakeboard::Parameters merged = *base;
    merged.rolling_resistance = r.rolling_resistance;
    merged.rolling_damping = r.rolling_damping;
    out << snakeboard::ParametersYamlSection(merged);
  } else {
    out << "snakeboard:\n";
    out << "  rolling_resistance: " << Num(r.rolling_resistance) << "\n";
    out << "  rolling_damping: " << Num(r.rolling_damping) << "   # 1/s\n";
  }
  out << "coast:\n";
  out << "  log: \"" << log_path << "\"\n";
  out << "  channel: " << channel << "\n";
  out << "  slope_assumed: " << Num(o.slope) << "   # rad along the direction of travel, uphill positive\n";
  out << "  damping_fitted: " << (o.fit_damping ? "true" : "false") << "\n";
  out << "  direction: " << (r.direction > 0 ? "forward" : "backward") << "\n";
  out << "  fit_interval_s: [" << Num(r.fit_from) << ", " << Num(r.fit_to) << "]\n";
  out << "  samples: " << r.samples << "\n";
  out << "  speed_m_s: [" << Num(r.start_speed) << ", " << Num(r.end_speed) << "]\n";
  out << "  constant_deceleration: " << Num(r.constant_deceleration) << "   # m/s^2, g (sin(slope) + cos(slope) Crr)\n";
  out << "  std: {rolling_resistance: " << Num(r.rolling_resistance_std)
      << ", rolling_damping: " << Num(r.rolling_damping_std) << "}   # 1-sigma from white residuals\n";
  out << "  rms_speed_residual: " << Num(r.rms_speed_residual) << "   # m/s\n";
  out << "  heading_change: " << Num(r.heading_change) << "   # rad over the fit\n";
  out << "  pad_rate_mean_abs: {phi_b: " << Num(r.pad_rate_mean_abs_b) << ", phi_f: " << Num(r.pad_rate_mean_abs_f)
      << "}   # rad/s\n";
  out << "  pivot_friction: not identified   # the pads barely turn while coasting (docs/bringup.md)\n";
  return out.str();
}

std::string CoastSummary(const CoastResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "coast-down %.2f-%.2f s, %.3f -> %.3f m/s (%d samples): rolling resistance %.5f (+-%.5f), "
                "rolling damping %.5f 1/s (+-%.5f), constant deceleration %.4f m/s^2, rms residual %.4f m/s\n",
                r.fit_from, r.fit_to, r.start_speed, r.end_speed, r.samples, r.rolling_resistance,
                r.rolling_resistance_std, r.rolling_damping, r.rolling_damping_std, r.constant_deceleration,
                r.rms_speed_residual);
  return buf;
}

}  // namespace csb::identify
