// The X-Y controller of the paper (eq. 17) generalised from x_d(y) to a path in any direction: the operator's
// path (operator_command_t path_x, path_y, path_closed) becomes a path frame in which the board's cross-track
// error and its rate, the path's tangent and its curvature ahead are read, and the end of an open path becomes a
// stop (the desired speed falls to zero there).
//
// The path is taken when a command brings a different one (the progress along it restarts); afterwards the board
// is projected onto the part of the path around its progress, so a figure-eight's crossing or a path doubling
// back is followed branch by branch. Storage for the largest path the operator gate accepts is reserved up front:
// nothing here allocates after construction.
#pragma once

#include <cstdint>

#include <csb/operator_command_t.hpp>
#include <csb/path_planning/path.h>

namespace csb::controller {

struct PathTracking {
  double s = 0;                 // progress along the path, m (past the end of an open path: > length)
  double cross_track = 0;       // m, > 0 left of the path
  double cross_track_rate = 0;  // m/s
  double heading = 0;           // tangent at the board, rad
  double curvature = 0;         // 1/m, at the board
  double curvature_ahead = 0;   // 1/m, at the lookahead point (steering feedforward)
  double remaining = 0;         // m to the end of an open path (negative past it); infinite on a closed path
};

class PathFollower {
 public:
  static constexpr int kMaxPoints = 10000;     // the operator gate's max_path_points
  static constexpr double kWindowBack = 0.5;   // m of path searched behind the progress made
  static constexpr double kWindowAhead = 1.0;  // m ahead: several ticks' travel, far less than any loop

  PathFollower() : path_(kMaxPoints) {}

  // Takes the command's path when it differs from the one held; no path (fewer than two points) stops following.
  void SetPath(const operator_command_t& command);
  // The same for `count` points x, y (world, m), joined last to first when closed.
  void SetPath(const double* x, const double* y, int32_t count, bool closed);
  bool active() const { return !path_.empty(); }
  const path_planning::Path& path() const { return path_; }

  // The board at (x, y) moving at (xd, yd); lookahead: the distance ahead whose curvature is the feedforward.
  PathTracking Track(double x, double y, double xd, double yd, double lookahead);

  // The desired speed along the path: the operator's, falling as sqrt(2 a d) over the last metres so that the
  // board stops at the end of an open path.
  static double StopSpeed(double desired, double remaining, double deceleration);

 private:
  static uint64_t Signature(const double* x, const double* y, int32_t count, bool closed);

  path_planning::Path path_;
  uint64_t signature_ = 0;
  bool have_signature_ = false;
  double progress_ = -1;  // < 0: not yet placed on the path (the first projection searches all of it)
};

}  // namespace csb::controller
