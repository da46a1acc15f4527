#include "csb/path_planning/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>


namespace csb::path_planning {
namespace {

std::string Fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

double SegmentDistance(Point2 a, Point2 b, Point2 p) {
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey);
}

// An 8-connected grid over the start, the goal and the obstacles, with a border.
class Grid {
 public:
  Grid(const PlanRequest& r, Point2 from, double grow) : cell_(r.grid) {
    double x0 = std::min(from.x, r.goal.x), x1 = std::max(from.x, r.goal.x);
    double y0 = std::min(from.y, r.goal.y), y1 = std::max(from.y, r.goal.y);
    for (const Circle& o : r.obstacles) {
      x0 = std::min(x0, o.x - o.radius), x1 = std::max(x1, o.x + o.radius);
      y0 = std::min(y0, o.y - o.radius), y1 = std::max(y1, o.y + o.radius);
    }
    const double border = 2.0 + grow;
    ox_ = x0 - border, oy_ = y0 - border;
    nx_ = static_cast<int>(std::ceil((x1 - x0 + 2 * border) / cell_)) + 1;
    ny_ = static_cast<int>(std::ceil((y1 - y0 + 2 * border) / cell_)) + 1;
    blocked_.assign(static_cast<size_t>(nx_) * ny_, 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Point2 c = Centre(i + j * nx_);
        for (const Circle& o : r.obstacles)
          if (std::hypot(c.x - o.x, c.y - o.y) < o.radius + grow) blocked_[i + j * nx_] = 1;
      }
  }
  int Cell(Point2 p) const {
    const int i = std::clamp(static_cast<int>(std::lround((p.x - ox_) / cell_)), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::lround((p.y - oy_) / cell_)), 0, ny_ - 1);
    return i + j * nx_;
  }
  Point2 Centre(int c) const { return {ox_ + (c % nx_) * cell_, oy_ + (c / nx_) * cell_}; }

  // A* with the octile distance; the route's cell centres from a to b, empty when none.
  std::vector<Point2> Route(int a, int b) const {
    if (blocked_[a] || blocked_[b]) return {};
    std::vector<double> cost(blocked_.size(), INFINITY);
    std::vector<int> parent(blocked_.size(), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const int bi = b % nx_, bj = b / nx_;
    auto heuristic = [&](int c) {
      const double dx = std::abs(c % nx_ - bi), dy = std::abs(c / nx_ - bj);
      return cell_ * (std::max(dx, dy) + (M_SQRT2 - 1) * std::min(dx, dy));
    };
    cost[a] = 0;
    open.push({heuristic(a), a});
    while (!open.empty()) {
      const auto [f, c] = open.top();
      open.pop();
      if (c == b) break;
      if (f - heuristic(c) > cost[c] + 1e-9) continue;
      const int ci = c % nx_, cj = c / nx_;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int i = ci + di, j = cj + dj;
          if ((di == 0 && dj == 0) || i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
          const int n = i + j * nx_;
          if (blocked_[n]) continue;
          const double g = cost[c] + cell_ * ((di != 0 && dj != 0) ? M_SQRT2 : 1.0);
          if (g < cost[n]) cost[n] = g, parent[n] = c, open.push({g + heuristic(n), n});
        }
    }
    if (parent[b] < 0 && a != b) return {};
    std::vector<Point2> route;
    for (int c = b; c >= 0; c = parent[c]) route.push_back(Centre(c));
    std::reverse(route.begin(), route.end());
    return route;
  }

 private:
  double cell_, ox_ = 0, oy_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> blocked_;
};

double MaxAbsCurvature(const std::vector<Point2>& points) {
  Path path(static_cast<int>(points.size()));
  if (!path.Assign(points, false)) return 0;
  double k = 0;
  for (int i = 1; i + 1 < path.size(); ++i) k = std::max(k, std::fabs(path.curvature_at_vertex(i)));
  return k;
}

}  // namespace

double MinClearance(const std::vector<Point2>& points, const std::vector<Circle>& obstacles) {
  double d = INFINITY;
  for (size_t i = 0; i + 1 < points.size(); ++i)
    for (const Circle& o : obstacles) d = std::min(d, SegmentDistance(points[i], points[i + 1], {o.x, o.y}) - o.radius);
  return d;
}

namespace {

// A search over board poses (x, y, heading) whose moves are short arcs of a few fixed curvatures within the
// limit (hybrid A*): every path it returns is rideable by construction, and every sampled point of every move is
// checked against the clearance. Poses are merged on a grid of position and heading.
class PoseSearch {
 public:
  static constexpr double kStep = 0.25;             // m, length of one move
  static constexpr double kCell = 0.1;              // m, position grid of the merged poses
  static constexpr int kHeadingBins = 72;           // 5 degrees
  static constexpr int kMaxExpansions = 400000;
  static constexpr double kGoalTolerance = 0.1;     // m: the path ends this close to the goal
  static constexpr double kCurvatureCost = 0.1;     // m of cost per m ridden at the curvature limit
  static constexpr double kSwitchCost = 0.2;        // m of cost per change of curvature by the limit
  static constexpr double kHeuristicWeight = 1.5;   // > 1: found faster, at most this much longer than shortest

  PoseSearch(const PlanRequest& q, double kappa_max, double clearance)
      : q_(q), kmax_(kappa_max), clearance_(clearance) {
    double x0 = std::min(q.start.x, q.goal.x), x1 = std::max(q.start.x, q.goal.x);
    double y0 = std::min(q.start.y, q.goal.y), y1 = std::max(q.start.y, q.goal.y);
    for (const Circle& o : q.obstacles) {
      x0 = std::min(x0, o.x - o.radius), x1 = std::max(x1, o.x + o.radius);
      y0 = std::min(y0, o.y - o.radius), y1 = std::max(y1, o.y + o.radius);
    }
    const double border = 2.5 / kappa_max;  // room for a full turn beside the field
    ox_ = x0 - border, oy_ = y0 - border;
    nx_ = static_cast<int>((x1 - x0 + 2 * border) / kCell) + 1;
    ny_ = static_cast<int>((y1 - y0 + 2 * border) / kCell) + 1;
  }

  // The path's points from the start to within kGoalTolerance of the goal; empty when none was found.
  std::vector<Point2> Run(int* expansions) {
    std::vector<int> best(static_cast<size_t>(nx_) * ny_ * kHeadingBins, -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    nodes_.push_back({q_.start.x, q_.start.y, q_.start_heading, 0.0, 0.0, -1});
    open.push({Heuristic(nodes_[0]), 0});
    const double kappas[5] = {-kmax_, -0.5 * kmax_, 0.0, 0.5 * kmax_, kmax_};
    *expansions = 0;
    while (!open.empty() && *expansions < kMaxExpansions) {
      const int i = open.top().second;
      open.pop();
      const int key = Key(nodes_[i]);
      if (key < 0 || (best[key] >= 0 && best[key] != i)) continue;
      ++*expansions;
      for (double kappa : kappas) {
        Node next;
        bool at_goal = false;
        if (!Move(nodes_[i], kappa, &next, &at_goal)) continue;
        next.g = nodes_[i].g + kStep * (1 + kCurvatureCost * std::fabs(kappa) / kmax_) +
                 kSwitchCost * std::fabs(kappa - nodes_[i].kappa) / kmax_;
        next.parent = i;
        if (at_goal) {
          nodes_.push_back(next);
          return Points(static_cast<int>(nodes_.size()) - 1);
        }
        const int k = Key(next);
        if (k < 0) continue;
        if (best[k] >= 0 && nodes_[best[k]].g <= next.g) continue;
        nodes_.push_back(next);
        best[k] = static_cast<int>(nodes_.size()) - 1;
        open.push({next.g + kHeuristicWeight * Heuristic(next), best[k]});
      }
    }
    return {};
  }

 private:
  struct Node {
    double x, y, heading, kappa, g;
    int parent;
    double length = kStep;  // of the move that led here (shorter when it ended at the goal)
  };

  double Heuristic(const Node& n) const { return std::hypot(q_.goal.x - n.x, q_.goal.y - n.y); }

  int Key(const Node& n) const {
    const int i = static_cast<int>(std::floor((n.x - ox_) / kCell)), j = static_cast<int>(std::floor((n.y - oy_) / kCell));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
    const double h = std::fmod(std::fmod(n.heading, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    const int b = std::min(kHeadingBins - 1, static_cast<int>(h / (2 * M_PI) * kHeadingBins));
    return (j * nx_ + i) * kHeadingBins + b;
  }

  static Node Advance(const Node& from, double kappa, double d) {
    Node n = from;
    if (std::fabs(kappa) < 1e-9) {
      n.x += d * std::cos(from.heading), n.y += d * std::sin(from.heading);
    } else {
      const double h1 = from.heading + kappa * d;
      n.x += (std::sin(h1) - std::sin(from.heading)) / kappa;
      n.y -= (std::cos(h1) - std::cos(from.heading)) / kappa;
      n.heading = h1;
    }
    n.kappa = kappa;
    return n;
  }

  bool Clear(double x, double y) const {
    for (const Circle& o : q_.obstacles)
      if (std::hypot(x - o.x, y - o.y) - o.radius < clearance_) return false;
    return true;
  }

  // The arc of one move, sampled every 5 cm: false when a sample comes too close to an obstacle.
  bool Move(const Node& from, double kappa, Node* out, bool* at_goal) const {
    constexpr int kSamples = 5;
    for (int k = 1; k <= kSamples; ++k) {
      const double d = kStep * k / kSamples;
      const Node n = Advance(from, kappa, d);
      if (!Clear(n.x, n.y)) return false;
      if (std::hypot(n.x - q_.goal.x, n.y - q_.goal.y) <= kGoalTolerance) {
        *out = n, out->length = d, *at_goal = true;
        return true;
      }
      *out = n;
    }
    return true;
  }

  std::vector<Point2> Points(int last) const {
    std::vector<int> chain;
    for (int i = last; i >= 0; i = nodes_[i].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    std::vector<Point2> pts = {{nodes_[chain[0]].x, nodes_[chain[0]].y}};
    for (size_t c = 1; c < chain.size(); ++c) {
      const Node& from = nodes_[chain[c - 1]];
      const Node& to = nodes_[chain[c]];
      const int n = std::max(1, static_cast<int>(std::ceil(to.length / q_.spacing)));
      for (int k = 1; k <= n; ++k) {
        const Node p = Advance(from, to.kappa, to.length * k / n);
        pts.push_back({p.x, p.y});
      }
    }
    return pts;
  }

  const PlanRequest& q_;
  double kmax_, clearance_;
  double ox_ = 0, oy_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace

PlanResult PlanPath(const PlanRequest& q) {
  PlanResult r;
  const CurvatureLimit limit = MaxCurvature(q.limits, q.speed);
  r.curvature_limit = limit.curvature;
  r.curvature_binding = limit.binding;
  const double clearance = q.board_half_width + q.margin;
  for (size_t i = 0; i < q.obstacles.size(); ++i) {
    const Circle& o = q.obstacles[i];
    if (std::hypot(q.goal.x - o.x, q.goal.y - o.y) < o.radius + clearance) {
      r.error = Fmt("the goal (%.3g, %.3g) is within %.3g m of obstacle ", q.goal.x, q.goal.y, clearance) +
                std::to_string(i + 1);
      return r;
    }
    if (std::hypot(q.start.x - o.x, q.start.y - o.y) < o.radius + clearance) {
      r.error = Fmt("the start (%.3g, %.3g) is within %.3g m of obstacle ", q.start.x, q.start.y, clearance) +
                std::to_string(i + 1);
      return r;
    }
  }
  // A way through with the clearance, whatever the turns, first: without one the pose search need not run.
  Grid grid(q, q.start, clearance);
  if (grid.Route(grid.Cell(q.start), grid.Cell(q.goal)).empty()) {
    r.error = Fmt("no route from the start to the goal (%.3g, %.3g) keeps %.3g m (board half-width %.3g m", q.goal.x,
                  q.goal.y, clearance, q.board_half_width) +
              Fmt(" + margin %.3g m) from the obstacles", q.margin);
    return r;
  }
  PoseSearch search(q, limit.curvature, clearance);
  int expansions = 0;
  r.points = search.Run(&expansions);
  if (!r.points.empty()) {
    r.ok = true;
    r.min_clearance = MinClearance(r.points, q.obstacles);
    r.max_curvature = MaxAbsCurvature(r.points);
    return r;
  }
  r.error = Fmt("there is a way around the obstacles to the goal (%.3g, %.3g), but none with turns of radius >= "
                "%.3g m from the start heading (", q.goal.x, q.goal.y, 1.0 / limit.curvature) +
            limit.binding + Fmt(" at %.3g m/s)", q.speed) +
            (expansions >= PoseSearch::kMaxExpansions ? " within the search's limit of poses" : "");
  return r;
}

}  // namespace csb::path_planning
