// sim_bridge's live viewer: MuJoCo's own OpenGL rendering in a GLFW window, following the board, with the contact
// points, contact forces and pushes drawn. It renders on the thread that opened it (GLFW wants its window and
// events on the main thread) at 60 Hz, while the simulation runs on a thread of its own; the two meet only in a
// StateSnapshot, so drawing never slows the 2 kHz loop. Mouse: left drag rotates, right drag zooms, the wheel
// zooms; the camera keeps following the board.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include "state_snapshot.h"

struct GLFWwindow;

namespace csb {

struct ViewerCamera {
  double distance = 3.0;     // m from the followed point
  double azimuth = 150.0;    // deg
  double elevation = -20.0;  // deg
  double height = 0.6;       // m, followed point above the board's centre
};

class LiveViewer {
 public:
  static constexpr int64_t kFramePeriodUs = 16667;  // 60 Hz

  // Opens a window showing state d of model m (the viewer draws from copies of both). Returns null and sets *error
  // when there is no display or no usable OpenGL.
  static std::unique_ptr<LiveViewer> Open(const mjModel* m, const mjData* d, const ViewerCamera& camera,
                                          std::string* error);
  ~LiveViewer();
  LiveViewer(const LiveViewer&) = delete;
  LiveViewer& operator=(const LiveViewer&) = delete;

  // Where the simulation loop offers its state after each step.
  StateSnapshot* snapshot() { return &snapshot_; }

  // Runs `simulation` on a thread of its own and draws its state on this thread until it returns; returns its
  // result. Closing the window stops the drawing, not the simulation.
  int RunAlongside(const std::function<int()>& simulation);

  int64_t frames() const { return frames_; }

 private:
  LiveViewer(const mjModel* m, const mjData* d, const ViewerCamera& camera, GLFWwindow* window);
  void DrawFrame();
  void FollowBoard();
  static void OnMouseButton(GLFWwindow* w, int button, int action, int mods);
  static void OnCursor(GLFWwindow* w, double x, double y);
  static void OnScroll(GLFWwindow* w, double dx, double dy);

  MjModelPtr model_;  // the simulation's model with the viewer's own visual settings
  MjDataPtr data_;
  StateSnapshot snapshot_;
  int64_t snapshot_version_ = 0;
  GLFWwindow* window_;
  ViewerCamera follow_;
  int board_body_ = -1;
  mjvCamera camera_;
  mjvOption option_;
  mjvScene scene_;
  mjrContext context_;
  int64_t frames_ = 0;
  bool left_down_ = false, right_down_ = false;
  double cursor_x_ = 0.0, cursor_y_ = 0.0;
};

}  // namespace csb
