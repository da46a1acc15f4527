// MuJoCo 2.2 offscreen rendering: an invisible GLFW window gives the OpenGL context (on a headless machine, of
// an Xvfb display), mjr_* draws into MuJoCo's offscreen framebuffer and reads back RGB pixels.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

namespace csb::render {

struct CameraSettings {
  double distance = 3.0;    // m from the look-at point
  double azimuth = 150.0;   // deg
  double elevation = -20.0; // deg
  double height = 0.6;      // m, look-at point above the board centre
};

class OffscreenRenderer {
 public:
  // Loads the scene and opens the context. On failure error() says why and nothing else may be called.
  OffscreenRenderer(const std::string& scene_path, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  const std::string& error() const { return error_; }
  int nq() const { return model_ ? model_->nq : 0; }

  // Draws the scene at qpos with the camera looking at (look_x, look_y); rgb gets width * height * 3 bytes,
  // top row first.
  void Render(const std::vector<double>& qpos, double look_x, double look_y, const CameraSettings& camera,
              std::vector<unsigned char>* rgb);

 private:
  std::string error_;
  int width_ = 0, height_ = 0;
  MjModelPtr model_;
  MjDataPtr data_;
  void* window_ = nullptr;  // GLFWwindow
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
  bool have_context_ = false;
};

}  // namespace csb::render
