#include "offscreen_renderer.h"

#include <cstring>
#include <utility>

#include <GLFW/glfw3.h>

namespace csb::render {

OffscreenRenderer::OffscreenRenderer(const std::string& scene_path, int width, int height)
    : width_(width), height_(height) {
  MjModelAndData mj = LoadMjModelAndData(scene_path, &error_);
  if (!mj) {
    error_ = "scene: " + error_;
    return;
  }
  model_ = std::move(mj.model);
  data_ = std::move(mj.data);
  if (!glfwInit()) {
    error_ = "no OpenGL: GLFW cannot open the display (DISPLAY='" +
             std::string(getenv("DISPLAY") ? getenv("DISPLAY") : "") +
             "'); on a headless machine run under xvfb-run, as tools/render does";
    return;
  }
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(width, height, "render", nullptr, nullptr);
  if (!window) {
    error_ = "no OpenGL: GLFW cannot create a window on the display (libgl1-mesa-dri missing?)";
    return;
  }
  window_ = window;
  glfwMakeContextCurrent(window);
  // The offscreen framebuffer is sized from the model: it must hold the whole frame.
  model_->vis.global.offwidth = width;
  model_->vis.global.offheight = height;
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_.get(), &scene_, 5000);
  mjr_makeContext(model_.get(), &context_, mjFONTSCALE_100);
  have_context_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) error_ = "no OpenGL offscreen framebuffer on this display";
}

OffscreenRenderer::~OffscreenRenderer() {
  if (have_context_) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  if (window_) glfwDestroyWindow(static_cast<GLFWwindow*>(window_));
}

void OffscreenRenderer::Render(const std::vector<double>& qpos, double look_x, double look_y,
                               const CameraSettings& camera, std::vector<unsigned char>* rgb) {
  std::memcpy(data_->qpos, qpos.data(), sizeof(mjtNum) * model_->nq);
  mj_kinematics(model_.get(), data_.get());  // positions only: the log holds no forces to show
  camera_.type = mjCAMERA_FREE;
  camera_.lookat[0] = look_x;
  camera_.lookat[1] = look_y;
  camera_.lookat[2] = camera.height;
  camera_.distance = camera.distance;
  camera_.azimuth = camera.azimuth;
  camera_.elevation = camera.elevation;
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  std::vector<unsigned char> bottom_up(static_cast<size_t>(width_) * height_ * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &context_);
  rgb->resize(bottom_up.size());
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgb->data() + y * row, bottom_up.data() + (height_ - 1 - y) * row, row);
  }
}

}  // namespace csb::render
