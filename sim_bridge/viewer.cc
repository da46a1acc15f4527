#include "viewer.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include <GLFW/glfw3.h>

#include <csb/monotonic_clock.h>

namespace csb {
namespace {

constexpr char kFollowedBody[] = "board";  // the scenes' snakeboard; without it the camera stays where it is
constexpr int kMaxGeoms = 5000;           // Cassie, the board, obstacles, contact points and force arrows
constexpr double kWeightArrowLength = 0.5;  // m: a contact force equal to the whole model's weight

std::string glfw_error;  // GLFW reports its errors through a C callback
void RecordGlfwError(int, const char* description) { glfw_error = description ? description : "unknown error"; }

// True on Mesa's software rasteriser. glGetString comes through GLFW, so the viewer needs no OpenGL library of its own.
bool SoftwareOpenGl() {
  using GetString = const GLubyte* (*)(GLenum);
  const auto get_string = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString"));
  const char* renderer = get_string ? reinterpret_cast<const char*>(get_string(GL_RENDERER)) : nullptr;
  return renderer && (std::strstr(renderer, "llvmpipe") || std::strstr(renderer, "softpipe"));
}

}  // namespace

std::unique_ptr<LiveViewer> LiveViewer::Open(const mjModel* m, const mjData* d, const ViewerCamera& camera,
                                             std::string* error) {
  glfwSetErrorCallback(RecordGlfwError);
  if (!glfwInit()) {
    *error = "--viewer needs a display (" + glfw_error +
             "); run without --viewer, or under xvfb-run for a display without a screen";
    return nullptr;
  }
  GLFWwindow* window = glfwCreateWindow(1280, 800, "sim_bridge: Cassie on the snakeboard", nullptr, nullptr);
  if (!window) {
    *error = "--viewer: cannot open an OpenGL window (" + glfw_error + ")";
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);  // the viewer paces itself at 60 Hz; a blocking swap would only add latency
  return std::unique_ptr<LiveViewer>(new LiveViewer(m, d, camera, window));
}

LiveViewer::LiveViewer(const mjModel* m, const mjData* d, const ViewerCamera& camera, GLFWwindow* window)
    : model_(mj_copyModel(nullptr, m)),
      data_(mj_copyData(nullptr, m, d)),
      snapshot_(m, kFramePeriodUs),
      window_(window),
      follow_(camera),
      board_body_(mj_name2id(m, mjOBJ_BODY, kFollowedBody)) {
  // MuJoCo draws a force f as an arrow of f * map.force / meanmass metres; the scenes' many light bodies would
  // make Cassie's foot forces taller than she is.
  const double weight = mj_getTotalmass(m) * mju_norm3(m->opt.gravity);
  if (weight > 0) model_->vis.map.force = kWeightArrowLength * model_->stat.meanmass / weight;
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
  camera_.distance = camera.distance;
  camera_.azimuth = camera.azimuth;
  camera_.elevation = camera.elevation;
  mjv_defaultOption(&option_);
  option_.flags[mjVIS_CONTACTPOINT] = 1;
  option_.flags[mjVIS_CONTACTFORCE] = 1;
  option_.flags[mjVIS_PERTFORCE] = 1;
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_.get(), &scene_, kMaxGeoms);
  mjr_defaultContext(&context_);
  mjr_makeContext(model_.get(), &context_, mjFONTSCALE_150);
  if (SoftwareOpenGl()) {
    // Mesa's software OpenGL (a virtual display): the 4096-pixel shadow map and the ground's reflection would take
    // seconds per frame on the CPU the simulation needs.
    scene_.flags[mjRND_SHADOW] = 0;
    scene_.flags[mjRND_REFLECTION] = 0;
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetMouseButtonCallback(window_, OnMouseButton);
  glfwSetCursorPosCallback(window_, OnCursor);
  glfwSetScrollCallback(window_, OnScroll);
}

LiveViewer::~LiveViewer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

int LiveViewer::RunAlongside(const std::function<int()>& simulation) {
  std::atomic<bool> done{false};
  int result = 0;
  std::thread sim_thread([&] {
    result = simulation();
    done = true;
  });
  const int64_t start_us = MonotonicMicros();
  bool window_open = true;
  auto next = std::chrono::steady_clock::now();
  while (!done) {
    glfwPollEvents();
    if (window_open && glfwWindowShouldClose(window_)) {
      glfwHideWindow(window_);
      window_open = false;
      std::fprintf(stderr, "sim_bridge: viewer closed; the simulation goes on\n");
    }
    if (window_open) DrawFrame();
    next += std::chrono::microseconds(kFramePeriodUs);
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;  // a slow frame (software OpenGL) is not caught up with a burst of frames
    std::this_thread::sleep_until(next);
  }
  sim_thread.join();
  const double seconds = 1e-6 * static_cast<double>(MonotonicMicros() - start_us);
  std::fprintf(stderr, "sim_bridge: viewer: %lld frames in %.1f s (%.1f Hz), %lld state copies, %lld skipped busy\n",
               static_cast<long long>(frames_), seconds, seconds > 0 ? frames_ / seconds : 0.0,
               static_cast<long long>(snapshot_.offers_taken()),
               static_cast<long long>(snapshot_.offers_skipped_busy()));
  return result;
}

void LiveViewer::DrawFrame() {
  // Contacts and their forces are recomputed from the copied state, outside the loop's thread.
  if (snapshot_.TakeNewer(data_.get(), &snapshot_version_)) mj_forward(model_.get(), data_.get());
  FollowBoard();
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjrRect viewport = {0, 0, 0, 0};
  glfwGetFramebufferSize(window_, &viewport.width, &viewport.height);
  mjr_render(viewport, &scene_, &context_);
  char time_text[64];
  std::snprintf(time_text, sizeof time_text, "t = %.2f s", data_->time);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, time_text, nullptr, &context_);
  glfwSwapBuffers(window_);
  ++frames_;
}

void LiveViewer::FollowBoard() {
  if (board_body_ < 0) return;
  const mjtNum* p = data_->xpos + 3 * board_body_;
  camera_.lookat[0] = p[0];
  camera_.lookat[1] = p[1];
  camera_.lookat[2] = p[2] + follow_.height;
}

void LiveViewer::OnMouseButton(GLFWwindow* w, int, int, int) {
  auto* v = static_cast<LiveViewer*>(glfwGetWindowUserPointer(w));
  v->left_down_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v->right_down_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(w, &v->cursor_x_, &v->cursor_y_);
}

void LiveViewer::OnCursor(GLFWwindow* w, double x, double y) {
  auto* v = static_cast<LiveViewer*>(glfwGetWindowUserPointer(w));
  const double dx = x - v->cursor_x_, dy = y - v->cursor_y_;
  v->cursor_x_ = x;
  v->cursor_y_ = y;
  if (!v->left_down_ && !v->right_down_) return;
  int height = 1;
  glfwGetWindowSize(w, nullptr, &height);
  if (height < 1) return;
  const int action = v->left_down_ ? mjMOUSE_ROTATE_H : mjMOUSE_ZOOM;
  mjv_moveCamera(v->model_.get(), action, dx / height, dy / height, &v->scene_, &v->camera_);
}

void LiveViewer::OnScroll(GLFWwindow* w, double, double dy) {
  auto* v = static_cast<LiveViewer*>(glfwGetWindowUserPointer(w));
  mjv_moveCamera(v->model_.get(), mjMOUSE_ZOOM, 0.0, -0.05 * dy, &v->scene_, &v->camera_);
}

}  // namespace csb
