// A straight course held while the operator does not turn: a two-point path from where the board was when the turn
// ended (or the ride began), along the desired heading. The heading alone does not hold a course: the drive gait's
// sway makes the board creep sideways of its mean heading (0.54 m in a 30 s ride at 0.5 m/s on the lossy board), and
// with a path the controller's follower holds the line with its cross-track loop. The course is resent unchanged (a
// changed path would restart the follower's progress along it) until the board is half-way along it; then the same
// line is moved on to start where the board is along it. A turn or a stand drops it. The radio's operator and the
// teleop hold their courses with it; the command's two path points are its only allocation.
#pragma once

#include <cmath>

#include <csb/operator_command_t.hpp>

namespace csb {

// The estimator's board pose (BOARD_STATE: world x, y in m, heading in rad): a ride starts from its heading and a
// held course is laid through its position.
struct BoardPose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

// A held course reaches this far ahead of its start, and is moved on at half of it, so that its end (where the path
// follower would stop the board) is never nearer than 500 m. It must stay short next to the controller's limit on
// path coordinates (operator_command_gate.h: 10 km from the origin): a 10 km course from a board just beside the
// origin lay outside it, and the controller refused every command that carried it.
inline constexpr double kHeldCourseLength = 1000.0;  // m

class HeldCourse {
 public:
  // One operator update of command `c`. Turning: no course (the heading loop turns the board), `c` left without
  // a path. Not turning: `c` carries the course laid through `board` along `heading` at the first such update,
  // unchanged after it but for being moved on along itself once the board has come half-way.
  void Update(bool turning, const BoardPose& board, double heading, operator_command_t* c) {
    if (turning) {
      held_ = false;
      return;
    }
    if (!held_) {
      x0_ = board.x;
      y0_ = board.y;
      cos_ = std::cos(heading);
      sin_ = std::sin(heading);
      held_ = true;
    }
    const double along = (board.x - x0_) * cos_ + (board.y - y0_) * sin_;
    if (along > 0.5 * kHeldCourseLength) {  // the same line, starting where the board is along it
      x0_ += along * cos_;
      y0_ += along * sin_;
    }
    c->num_path_points = 2;
    c->path_x = {x0_, x0_ + kHeldCourseLength * cos_};
    c->path_y = {y0_, y0_ + kHeldCourseLength * sin_};
    c->path_closed = false;
  }
  // A stand (or the end of a ride): the next ride lays a new course.
  void Drop() { held_ = false; }
  bool held() const { return held_; }

 private:
  bool held_ = false;
  double x0_ = 0.0, y0_ = 0.0;    // m, world: where the course starts
  double cos_ = 1.0, sin_ = 0.0;  // its direction
};

}  // namespace csb
