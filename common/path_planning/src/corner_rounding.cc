#include "csb/path_planning/corner_rounding.h"

#include <csb/geometry.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace csb::path_planning {
namespace {

struct Corner {
  double turn = 0;     // signed turn angle at the vertex, rad
  double tangent = 0;  // distance from the vertex to each tangent point, m
};

std::vector<Point2> WithoutRepeats(const std::vector<Point2>& in, bool closed) {
  std::vector<Point2> out;
  for (const Point2& p : in)
    if (out.empty() || std::hypot(p.x - out.back().x, p.y - out.back().y) > 1e-6) out.push_back(p);
  if (closed && out.size() > 2 && std::hypot(out[0].x - out.back().x, out[0].y - out.back().y) <= 1e-6)
    out.pop_back();
  return out;
}

void AppendLine(Point2 a, Point2 b, double spacing, std::vector<Point2>* out) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
  for (int k = 1; k <= n; ++k) out->push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
}

// The arc from the tangent point before vertex v to the one after it.
void AppendArc(Point2 v, double in_heading, const Corner& c, double spacing, std::vector<Point2>* out) {
  const double radius = c.tangent / std::tan(std::fabs(c.turn) / 2);
  const double side = c.turn > 0 ? 1.0 : -1.0;  // centre to the left for a left turn
  const Point2 start{v.x - c.tangent * std::cos(in_heading), v.y - c.tangent * std::sin(in_heading)};
  const Point2 centre{start.x - side * radius * std::sin(in_heading), start.y + side * radius * std::cos(in_heading)};
  const double a0 = std::atan2(start.y - centre.y, start.x - centre.x);
  const int n = std::max(1, static_cast<int>(std::ceil(radius * std::fabs(c.turn) / spacing)));
  for (int k = 1; k <= n; ++k) {
    const double a = a0 + c.turn * k / n;
    out->push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
}

}  // namespace

RoundedPath RoundCorners(const std::vector<Point2>& waypoints, double min_radius, double preferred_radius,
                         double spacing, bool closed) {
  RoundedPath r;
  const std::vector<Point2> w = WithoutRepeats(waypoints, closed);
  const int n = static_cast<int>(w.size());
  if (n < 2 || (closed && n < 3)) {
    r.error = "a path needs at least two distinct points (three for a closed one)";
    return r;
  }
  const int legs = closed ? n : n - 1;
  std::vector<double> heading(legs), length(legs);
  for (int i = 0; i < legs; ++i) {
    const Point2 a = w[i], b = w[(i + 1) % n];
    heading[i] = std::atan2(b.y - a.y, b.x - a.x);
    length[i] = std::hypot(b.x - a.x, b.y - a.y);
  }
  // Corner k sits at vertex k between leg k-1 and leg k; the ends of an open path have none.
  std::vector<Corner> corner(n);
  for (int k = closed ? 0 : 1; k < (closed ? n : n - 1); ++k) {
    corner[k].turn = WrapAngle(heading[k] - heading[(k - 1 + legs) % legs]);
    if (std::fabs(corner[k].turn) > M_PI - 1e-3) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "waypoint %d (%.3g, %.3g) reverses the path: doubling back needs a turn "
                    "of radius >= %.3g m drawn as waypoints", k, w[k].x, w[k].y, min_radius);
      r.error = buf;
      return r;
    }
    corner[k].tangent = preferred_radius * std::tan(std::fabs(corner[k].turn) / 2);
  }
  // Each leg is shared by the corners at its two ends: when they need more than its length, both shrink in
  // proportion.
  std::vector<double> scale(n, 1.0);
  for (int i = 0; i < legs; ++i) {
    const int a = i, b = (i + 1) % n;
    const double need = corner[a].tangent + corner[b].tangent;
    if (need > length[i]) {
      const double f = length[i] / need;
      scale[a] = std::min(scale[a], f), scale[b] = std::min(scale[b], f);
    }
  }
  r.min_radius = INFINITY;
  for (int k = 0; k < n; ++k) {
    if (corner[k].turn == 0.0) continue;
    corner[k].tangent *= scale[k];
    const double radius = corner[k].tangent / std::tan(std::fabs(corner[k].turn) / 2);
    if (radius < min_radius * (1 - 1e-9)) {
      char buf[240];
      std::snprintf(buf, sizeof buf, "the corner at waypoint %d (%.3g, %.3g) turns by %.0f deg with legs of %.3g "
                    "and %.3g m: the widest arc that fits has radius %.3g m, the board needs >= %.3g m",
                    k, w[k].x, w[k].y, std::fabs(corner[k].turn) * 180 / M_PI, length[(k - 1 + legs) % legs],
                    length[k % legs], radius, min_radius);
      r.error = buf;
      return r;
    }
    r.min_radius = std::min(r.min_radius, radius);
  }
  // Sample: from each corner's exit tangent point along the leg to the next corner's entry, then its arc.
  auto exit_point = [&](int k) {
    const double h = heading[k % legs];
    return Point2{w[k].x + corner[k].tangent * std::cos(h), w[k].y + corner[k].tangent * std::sin(h)};
  };
  auto entry_point = [&](int k) {
    const double h = heading[(k - 1 + legs) % legs];
    return Point2{w[k].x - corner[k].tangent * std::cos(h), w[k].y - corner[k].tangent * std::sin(h)};
  };
  const Point2 first = closed ? exit_point(0) : w[0];
  r.points.push_back(first);
  for (int i = 0; i < legs; ++i) {
    const int b = (i + 1) % n;
    AppendLine(r.points.back(), entry_point(b), spacing, &r.points);
    if (corner[b].turn != 0.0) AppendArc(w[b], heading[i], corner[b], spacing, &r.points);
  }
  if (closed) r.points.pop_back();  // the last arc ends where the path began
  r.ok = true;
  return r;
}

}  // namespace csb::path_planning
