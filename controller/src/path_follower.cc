#include "csb/controller/path_follower.h"

#include <algorithm>
#include <cmath>

namespace csb::controller {

// FNV-1a over the command's path bytes: a different path (any point moved, a point more, open or closed) is
// taken, the same one resent every operator cycle is not, without keeping a copy of the raw points.
uint64_t PathFollower::Signature(const double* x, const double* y, int32_t count, bool path_closed) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t bytes) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  const int32_t n = count;
  const int8_t closed = path_closed ? 1 : 0;
  mix(&n, sizeof n);
  mix(&closed, sizeof closed);
  if (n > 0) {
    mix(x, sizeof(double) * n);
    mix(y, sizeof(double) * n);
  }
  return h;
}

void PathFollower::SetPath(const operator_command_t& c) {
  SetPath(c.path_x.data(), c.path_y.data(), c.num_path_points, c.path_closed);
}

void PathFollower::SetPath(const double* x, const double* y, int32_t count, bool closed) {
  const uint64_t signature = Signature(x, y, count, closed);
  if (have_signature_ && signature == signature_) return;
  signature_ = signature;
  have_signature_ = true;
  progress_ = -1;
  if (count < 2 || !path_.Assign(x, y, count, closed))
    path_.Clear();
}

PathTracking PathFollower::Track(double x, double y, double xd, double yd, double lookahead) {
  PathTracking t;
  if (path_.empty()) return t;
  const path_planning::PathPoint p = path_.Project(x, y, progress_, kWindowBack, kWindowAhead);
  progress_ = std::max(0.0, p.s);
  t.s = p.s;
  t.cross_track = p.cross_track;
  t.cross_track_rate = -std::sin(p.heading) * xd + std::cos(p.heading) * yd;
  t.heading = p.heading;
  t.curvature = p.curvature;
  t.curvature_ahead = path_.At(p.s + std::max(0.0, lookahead)).curvature;
  t.remaining = path_.closed() ? INFINITY : path_.length() - p.s;
  return t;
}

double PathFollower::StopSpeed(double desired, double remaining, double deceleration) {
  if (!(remaining > 0)) return 0.0;
  return std::min(desired, std::sqrt(2.0 * deceleration * remaining));
}

}  // namespace csb::controller
