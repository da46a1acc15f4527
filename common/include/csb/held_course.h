// A straight course held while the operator does not turn: a two-point path from where the board was when the turn
// ended (or the ride began), along the desired heading, far longer than any ride. The heading alone does not hold a
// course: the drive gait's sway makes the board creep sideways of its mean heading (0.54 m in a 30 s ride at
// 0.5 m/s on the lossy board), and with a path the controller's follower holds the line with its cross-track loop.
// The course is laid once and resent unchanged (a changed path would restart the follower's progress along it); a
// turn or a stand drops it. The radio's operator and the teleop hold their courses with it. No allocation.
#pragma once

#include <cmath>
#include <optional>

namespace csb {

// The estimator's board pose (BOARD_STATE: world x, y in m, heading in rad): a ride starts from its heading and a
// held course is laid through its position.
struct BoardPose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

// A straight course from (x0, y0) to (x1, y1), world frame, m.
struct CourseLine {
  double x0 = 0.0, y0 = 0.0;
  double x1 = 0.0, y1 = 0.0;
};

// A held course reaches this far ahead of the board: beyond any ride, so its end (where the controller's path
// follower would stop the board) is never near.
inline constexpr double kHeldCourseLength = 10000.0;  // m

class HeldCourse {
 public:
  // One operator update. Turning: no course (the heading loop turns the board). Not turning: the course laid
  // through `board` along `heading` at the first such update, unchanged after it.
  std::optional<CourseLine> Update(bool turning, const BoardPose& board, double heading) {
    if (turning) {
      held_ = false;
      return std::nullopt;
    }
    if (!held_) {
      line_ = {board.x, board.y, board.x + kHeldCourseLength * std::cos(heading),
               board.y + kHeldCourseLength * std::sin(heading)};
      held_ = true;
    }
    return line_;
  }
  // A stand (or the end of a ride): the next ride lays a new course.
  void Drop() { held_ = false; }
  bool held() const { return held_; }

 private:
  bool held_ = false;
  CourseLine line_{};
};

}  // namespace csb
