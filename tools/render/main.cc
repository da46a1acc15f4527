// render: a logged simulation run drawn offscreen with MuJoCo into an MP4 (needs an OpenGL display: tools/render
// starts one with xvfb-run on a headless machine).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csb/parse_flags.h>


#include "offscreen_renderer.h"
#include "qpos_frames.h"
#include "report_scene.h"
#include "video_encoder.h"

namespace {

// Without a display, runs this same command again under xvfb-run (a private X server with Mesa's software OpenGL).
// Returns only when that is impossible.
void ReexecUnderXvfb(int argc, char** argv) {
  const char* display = std::getenv("DISPLAY");
  if ((display && *display) || std::getenv("CSB_RENDER_UNDER_XVFB")) return;
  setenv("CSB_RENDER_UNDER_XVFB", "1", 1);
  std::vector<char*> args = {const_cast<char*>("xvfb-run"), const_cast<char*>("-a"), const_cast<char*>("-s"),
                             const_cast<char*>("-screen 0 1280x1024x24")};
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execvp(args[0], args.data());
  std::fprintf(stderr, "render: no DISPLAY and no xvfb-run (install the Debian package xvfb)\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace csb::render;
  CLI::App app{"render: a logged run (SIM_GROUND_TRUTH qpos) rendered offscreen with MuJoCo into an MP4"};
  std::string log_path, out_path = "run.mp4", scene, ffmpeg = "ffmpeg";
  int width = 640, height = 480;
  double fps = 30.0;
  CameraSettings camera;
  bool quiet = false;
  app.add_option("log", log_path, "lcm-logger log of a simulation run (a report's run.lcmlog)")->required();
  app.add_option("--out", out_path, "MP4 to write");
  app.add_option("--scene", scene, "the MJCF scene the run used (default: the one its report records)")
      ->check(CLI::ExistingFile);
  app.add_option("--width", width, "pixels (even)")->check(CLI::Range(16, 3840));
  app.add_option("--height", height, "pixels (even)")->check(CLI::Range(16, 2160));
  app.add_option("--fps", fps, "frames per second of the video")->check(CLI::Range(1.0, 240.0));
  app.add_option("--distance", camera.distance, "camera distance from the board [m]")->check(CLI::PositiveNumber);
  app.add_option("--azimuth", camera.azimuth, "camera azimuth [deg]");
  app.add_option("--elevation", camera.elevation, "camera elevation [deg]");
  app.add_option("--ffmpeg", ffmpeg, "ffmpeg program");
  app.add_flag("--quiet", quiet, "no progress lines");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (width % 2 || height % 2) {
    std::fprintf(stderr, "render: --width and --height must be even (yuv420p)\n");
    return 2;
  }
  if (scene.empty()) {
    std::string error;
    scene = SceneOfReport(log_path, &error);
    if (scene.empty()) {
      std::fprintf(stderr, "render: %s\n", error.c_str());
      return 2;
    }
  }

  ReexecUnderXvfb(argc, argv);
  OffscreenRenderer renderer(scene, width, height);
  if (!renderer.error().empty() && renderer.nq() == 0) {
    std::fprintf(stderr, "render: %s\n", renderer.error().c_str());
    return 2;
  }
  QposFrames frames;
  const std::string read_error = ReadQposFrames(log_path, fps, renderer.nq(), &frames);
  if (!read_error.empty()) {
    std::fprintf(stderr, "render: %s\n", read_error.c_str());
    return 2;
  }
  if (!renderer.error().empty()) {
    std::fprintf(stderr, "render: %s\n", renderer.error().c_str());
    return 3;
  }
  VideoEncoder encoder;
  std::string error = encoder.Open(ffmpeg, out_path, width, height, fps);
  std::vector<unsigned char> rgb;
  for (size_t k = 0; error.empty() && k < frames.qpos.size(); ++k) {
    renderer.Render(frames.qpos[k], frames.board_xy[2 * k], frames.board_xy[2 * k + 1], camera, &rgb);
    if (!encoder.Write(rgb)) error = "ffmpeg stopped reading frames";
    if (!quiet && (k % static_cast<size_t>(fps * 2) == 0 || k + 1 == frames.qpos.size())) {
      std::fprintf(stderr, "render: frame %zu / %zu (t = %.1f s)\n", k + 1, frames.qpos.size(), k / fps);
    }
  }
  const std::string finish_error = encoder.Finish();
  if (error.empty()) error = finish_error;
  if (!error.empty()) {
    std::fprintf(stderr, "render: %s\n", error.c_str());
    return 4;
  }
  std::printf("%zu frames, %dx%d at %.6g fps, %.2f s of the run in %s: %s\n", frames.qpos.size(), width, height,
              fps, frames.duration, scene.c_str(), out_path.c_str());
  return 0;
}
