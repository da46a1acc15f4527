// A path in the ground plane as a polyline with arc length, tangent and curvature at every vertex, and the
// projection of a point onto it in a window of arc length around a hint, so that paths that cross themselves
// (figure-eights) or double back are followed piece by piece, never jumped across.
//
// Signs: heading is the world yaw of the direction of travel; curvature > 0 turns counter-clockwise (left);
// cross_track > 0 when the point lies to the left of the direction of travel.
#pragma once

#include <vector>

namespace csb::path_planning {

struct Point2 {
  double x = 0, y = 0;
};

// Where a point projects onto the path.
struct PathPoint {
  double s = 0;            // arc length of the foot point, m (past the end of an open path: > length)
  double x = 0, y = 0;     // foot point, world m
  double heading = 0;      // tangent, rad
  double curvature = 0;    // 1/m, interpolated between the vertices
  double cross_track = 0;  // signed distance of the point from the path, m
};

class Path {
 public:
  // capacity: the most points Assign takes; storage is reserved here, so Assign and Project never allocate.
  explicit Path(int capacity = 0);

  // Points closer than 1 mm to their predecessor are merged. A closed path joins its last point to its first (a
  // repeated first point at the end is dropped). False, and the path left empty, for fewer than two distinct
  // points, more than the capacity, or a non-finite coordinate.
  bool Assign(const double* x, const double* y, int n, bool closed);
  bool Assign(const std::vector<Point2>& points, bool closed);
  void Clear();

  bool empty() const { return x_.size() < 2; }
  bool closed() const { return closed_; }
  int size() const { return static_cast<int>(x_.size()); }
  double length() const { return length_; }
  Point2 point(int i) const { return {x_[i], y_[i]}; }
  double curvature_at_vertex(int i) const { return kappa_[i]; }

  // The nearest point among the segments that overlap [s_hint - back, s_hint + ahead] (wrapped on a closed
  // path); the whole path when s_hint < 0. Past the ends of an open path the foot moves along the end tangents.
  PathPoint Project(double x, double y, double s_hint, double back, double ahead) const;
  // The point at arc length s: wrapped on a closed path, clamped on an open one.
  PathPoint At(double s) const;

 private:
  int segments() const { return closed_ ? size() : size() - 1; }
  int next(int i) const { return i + 1 == size() ? 0 : i + 1; }
  void Derive();
  // Foot point on segment i at fraction t (not clamped), with the interpolated tangent and curvature.
  PathPoint OnSegment(int i, double t) const;
  void Search(int first, int last, double x, double y, double* best_d2, int* best_i, double* best_t) const;
  int SegmentAt(double s) const;  // the segment whose arc-length range holds s in [0, length]

  std::vector<double> x_, y_, s_, heading_, kappa_;  // per vertex; s_ has one more entry on a closed path
  double length_ = 0;
  bool closed_ = false;
};

}  // namespace csb::path_planning
