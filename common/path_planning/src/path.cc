#include "csb/path_planning/path.h"

#include <csb/geometry.h>

#include <algorithm>
#include <cmath>

namespace csb::path_planning {
namespace {

constexpr double kMergeDistance = 1e-3;  // m: closer points are one point

// Signed curvature of the circle through a, b, c (Menger curvature).
double CurvatureThrough(double ax, double ay, double bx, double by, double cx, double cy) {
  const double abx = bx - ax, aby = by - ay, bcx = cx - bx, bcy = cy - by;
  const double cross = abx * bcy - aby * bcx;
  const double denom = std::hypot(abx, aby) * std::hypot(bcx, bcy) * std::hypot(cx - ax, cy - ay);
  return denom > 0 ? 2.0 * cross / denom : 0.0;
}

}  // namespace

Path::Path(int capacity) {
  for (auto* v : {&x_, &y_, &s_, &heading_, &kappa_}) v->reserve(static_cast<size_t>(capacity) + 1);
}

void Path::Clear() {
  for (auto* v : {&x_, &y_, &s_, &heading_, &kappa_}) v->clear();
  length_ = 0;
  closed_ = false;
}

bool Path::Assign(const std::vector<Point2>& points, bool closed) {
  Clear();
  if (points.size() + 1 > x_.capacity()) {
    for (auto* v : {&x_, &y_, &s_, &heading_, &kappa_}) v->reserve(points.size() + 1);
  }
  std::vector<double> xs(points.size()), ys(points.size());
  for (size_t i = 0; i < points.size(); ++i) xs[i] = points[i].x, ys[i] = points[i].y;
  return Assign(xs.data(), ys.data(), static_cast<int>(points.size()), closed);
}

bool Path::Assign(const double* x, const double* y, int n, bool closed) {
  Clear();
  if (n < 2 || static_cast<size_t>(n) + 1 > x_.capacity()) return false;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) return Clear(), false;
    if (!x_.empty() && std::hypot(x[i] - x_.back(), y[i] - y_.back()) < kMergeDistance) continue;
    x_.push_back(x[i]);
    y_.push_back(y[i]);
  }
  if (closed && x_.size() > 2 && std::hypot(x_.back() - x_[0], y_.back() - y_[0]) < kMergeDistance) {
    x_.pop_back();
    y_.pop_back();
  }
  if (x_.size() < 2 || (closed && x_.size() < 3)) return Clear(), false;
  closed_ = closed;
  Derive();
  return true;
}

// Arc length, vertex tangents (the mean direction of the two segments) and vertex curvatures.
void Path::Derive() {
  const int n = size();
  s_.assign(1, 0.0);
  for (int i = 0; i < segments(); ++i) s_.push_back(s_.back() + std::hypot(x_[next(i)] - x_[i], y_[next(i)] - y_[i]));
  length_ = s_.back();
  heading_.assign(n, 0.0);
  kappa_.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const bool has_prev = closed_ || i > 0, has_next = closed_ || i + 1 < n;
    const int p = i == 0 ? n - 1 : i - 1, q = next(i);
    double dx = 0, dy = 0;
    if (has_prev) {
      const double len = std::hypot(x_[i] - x_[p], y_[i] - y_[p]);
      dx += (x_[i] - x_[p]) / len, dy += (y_[i] - y_[p]) / len;
    }
    if (has_next) {
      const double len = std::hypot(x_[q] - x_[i], y_[q] - y_[i]);
      dx += (x_[q] - x_[i]) / len, dy += (y_[q] - y_[i]) / len;
    }
    heading_[i] = std::atan2(dy, dx);
    if (has_prev && has_next) kappa_[i] = CurvatureThrough(x_[p], y_[p], x_[i], y_[i], x_[q], y_[q]);
  }
  if (!closed_) kappa_[0] = kappa_[1], kappa_[n - 1] = kappa_[n - 2];  // the ends continue their neighbours
}

PathPoint Path::OnSegment(int i, double t) const {
  const int j = next(i);
  const double seg = s_[i + 1] - s_[i];
  const double tc = std::clamp(t, 0.0, 1.0);
  PathPoint p;
  p.s = s_[i] + t * seg;
  p.x = x_[i] + t * (x_[j] - x_[i]);
  p.y = y_[i] + t * (y_[j] - y_[i]);
  p.heading = WrapAngle(heading_[i] + tc * WrapAngle(heading_[j] - heading_[i]));
  p.curvature = kappa_[i] + tc * (kappa_[j] - kappa_[i]);
  return p;
}

void Path::Search(int first, int last, double x, double y, double* best_d2, int* best_i, double* best_t) const {
  for (int i = first; i <= last; ++i) {
    const int j = next(i);
    const double ex = x_[j] - x_[i], ey = y_[j] - y_[i];
    const double len2 = ex * ex + ey * ey;
    const double t = std::clamp(((x - x_[i]) * ex + (y - y_[i]) * ey) / len2, 0.0, 1.0);
    const double dx = x - (x_[i] + t * ex), dy = y - (y_[i] + t * ey);
    const double d2 = dx * dx + dy * dy;
    if (d2 < *best_d2) *best_d2 = d2, *best_i = i, *best_t = t;
  }
}

int Path::SegmentAt(double s) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  return std::clamp(static_cast<int>(it - s_.begin()) - 1, 0, segments() - 1);
}

PathPoint Path::Project(double x, double y, double s_hint, double back, double ahead) const {
  if (empty()) return {};
  double best_d2 = INFINITY, best_t = 0;
  int best_i = 0;
  if (s_hint < 0 || back + ahead >= length_) {
    Search(0, segments() - 1, x, y, &best_d2, &best_i, &best_t);
  } else if (!closed_) {
    Search(SegmentAt(std::max(0.0, s_hint - back)), SegmentAt(std::min(length_, s_hint + ahead)), x, y, &best_d2,
           &best_i, &best_t);
  } else {
    const double lo = std::fmod(std::fmod(s_hint - back, length_) + length_, length_);
    const double hi = std::fmod(std::fmod(s_hint + ahead, length_) + length_, length_);
    const int a = SegmentAt(lo), b = SegmentAt(hi);
    if (a <= b) {
      Search(a, b, x, y, &best_d2, &best_i, &best_t);
    } else {  // the window wraps past the start
      Search(a, segments() - 1, x, y, &best_d2, &best_i, &best_t);
      Search(0, b, x, y, &best_d2, &best_i, &best_t);
    }
  }
  // Past an end of an open path the foot runs on along the end segment's line: the error stays a cross-track
  // error and the arc length says how far past the end the point is.
  const int i = best_i;
  const int j = next(i);
  const double ex = x_[j] - x_[i], ey = y_[j] - y_[i];
  double t = best_t;
  if (!closed_ && ((i == 0 && t == 0.0) || (i == segments() - 1 && t == 1.0)))
    t = ((x - x_[i]) * ex + (y - y_[i]) * ey) / (ex * ex + ey * ey);
  PathPoint p = OnSegment(i, t);
  const double seg_heading = std::atan2(ey, ex);
  p.cross_track = -std::sin(seg_heading) * (x - p.x) + std::cos(seg_heading) * (y - p.y);
  return p;
}

PathPoint Path::At(double s) const {
  if (empty()) return {};
  if (closed_) s = std::fmod(std::fmod(s, length_) + length_, length_);
  s = std::clamp(s, 0.0, length_);
  const int i = SegmentAt(s);
  const double seg = s_[i + 1] - s_[i];
  return OnSegment(i, seg > 0 ? (s - s_[i]) / seg : 0.0);
}

}  // namespace csb::path_planning
