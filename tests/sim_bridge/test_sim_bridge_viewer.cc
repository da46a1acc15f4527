// sim_bridge --viewer under a virtual X display (ctest runs this under xvfb-run): the live window, screenshotted
// by ImageMagick's `import` as a user would see it, shows Cassie standing on the board. The lockstep client holds
// the simulation still while the screenshot is taken, so the picture is of a known moment (t = 0.2 s, standing).
// Pixels are classed by the scene's colours: the board's pads (blue back pad, orange front pad), Cassie's grey
// links, and the rest (ground, sky).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/motor_command_t.hpp>
#include <csb/robot_output_t.hpp>

#include <csb/process/child_process.h>
#include "joint_pd_hold.h"
#include "temp_path.h"

namespace csb {
namespace {

using process::ChildProcess;
using process::ReadFile;

constexpr const char* kUrl = channel::kDefaultLcmUrl;
constexpr int64_t kHoldAtSeq = 400;  // 0.2 s: Cassie standing on the board, held up by the PD client

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* At(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// Reads a binary PPM (P6, maxval 255) as written by ImageMagick's convert.
bool ReadPpm(const std::string& path, Image* image) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  int maxval = 0;
  const bool header = std::fscanf(f, "P6 %d %d %d", &image->width, &image->height, &maxval) == 3 && maxval == 255 &&
                      std::fgetc(f) != EOF;
  bool ok = header && image->width > 0 && image->height > 0;
  if (ok) {
    image->rgb.resize(static_cast<size_t>(image->width) * image->height * 3);
    ok = std::fread(image->rgb.data(), 1, image->rgb.size(), f) == image->rgb.size();
  }
  std::fclose(f);
  return ok;
}

enum class PixelClass { kBackPad, kFrontPad, kCassie, kOther };

// The scene's colours under MuJoCo's lights: back pad rgba 0.15 0.45 0.8, front pad 0.8 0.3 0.15, Cassie's links
// 0.55 0.57 0.6 (a light neutral grey); the ground's checker is a darker blue-grey, the sky black.
PixelClass Classify(const unsigned char* p) {
  const int r = p[0], g = p[1], b = p[2];
  if (b > 120 && b - r > 70 && b - g > 20) return PixelClass::kBackPad;
  if (r > 120 && r - g > 60 && r - b > 70) return PixelClass::kFrontPad;
  if (r > 110 && std::abs(r - g) < 14 && b - r >= -8 && b - r < 16) return PixelClass::kCassie;
  return PixelClass::kOther;
}

struct Region {
  long count = 0;
  double sum_x = 0, sum_y = 0;
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
  void Add(int x, int y) {
    ++count;
    sum_x += x, sum_y += y;
    min_x = std::min(min_x, x), max_x = std::max(max_x, x), min_y = std::min(min_y, y), max_y = std::max(max_y, y);
  }
  double cx() const { return sum_x / count; }
  double cy() const { return sum_y / count; }
};

struct Regions {
  Region back_pad, front_pad, cassie;
};

Regions ClassifyImage(const Image& image) {
  Regions out;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (x < 300 && y < 60) continue;  // the viewer's time text (white, top left) is not part of the scene
      switch (Classify(image.At(x, y))) {
        case PixelClass::kBackPad: out.back_pad.Add(x, y); break;
        case PixelClass::kFrontPad: out.front_pad.Add(x, y); break;
        case PixelClass::kCassie: out.cassie.Add(x, y); break;
        default: break;
      }
    }
  }
  return out;
}

// Answers every sample with a joint-PD hold, except that at kHoldAtSeq it stops answering until released: the
// lockstep simulation waits there (and republishes the sample every 200 ms).
class HoldingClient {
 public:
  explicit HoldingClient(lcm::LCM* lcm) : lcm_(lcm) { lcm->subscribe(channel::kRobotOutput, &HoldingClient::On, this); }
  bool holding() const { return latest_seq_ >= kHoldAtSeq && !released_; }
  void Release() { released_ = true; }

 private:
  void On(const lcm::ReceiveBuffer*, const std::string&, const robot_output_t* msg) {
    latest_seq_ = msg->seq;
    if (holding()) return;
    motor_command_t cmd{};
    hold_.Compute(*msg, &cmd);
    lcm_->publish(channel::kMotorCommand, &cmd);
  }
  lcm::LCM* lcm_;
  JointPdHold hold_;
  int64_t latest_seq_ = -1;
  bool released_ = false;
};

int Shell(const std::string& command) { return std::system(command.c_str()); }

TEST(SimBridgeViewer, ScreenshotShowsCassieStandingOnTheBoard) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "no DISPLAY: this test runs under xvfb-run (see CMakeLists.txt)";
  csb::Lcm lcm(kUrl);
  ASSERT_TRUE(lcm.good());
  HoldingClient client(&lcm);
  const std::string dir = csb::test::TempPath("viewer");
  ASSERT_EQ(Shell("mkdir -p " + dir), 0);
  const std::string log = dir + "/sim_bridge.log", png = dir + "/screenshot.png", ppm = dir + "/screenshot.ppm";
  ChildProcess sim({CSB_SIM_BRIDGE, "--viewer", "--lockstep", "--no-noise", "--duration", "0.25", "--give-up", "90",
                    "--lcm-url", kUrl},
                   log);
  for (int i = 0; i < 60000 && sim.Running() && !client.holding(); ++i) HandleAvailable(&lcm, 1);
  ASSERT_TRUE(client.holding()) << ReadFile(log);
  // The window shows the held state from the next frame it draws on; software OpenGL on a loaded machine takes
  // seconds for the first frames, so the screenshot is taken again until the frame has something drawn in it.
  Image image;
  Regions r;
  const std::string screenshot = "import -display " + std::string(display) + " -window root " + png +
                                 " && convert " + png + " -depth 8 " + ppm;
  for (int attempt = 0; attempt < 60; ++attempt) {
    for (int i = 0; i < 1000; ++i) HandleAvailable(&lcm, 1);
    ASSERT_EQ(Shell(screenshot), 0) << "import/convert failed";
    ASSERT_TRUE(ReadPpm(ppm, &image)) << ppm;
    r = ClassifyImage(image);
    if (r.back_pad.count + r.front_pad.count + r.cassie.count > 0) break;  // not the blank window any more
  }
  client.Release();
  for (int i = 0; i < 60000 && sim.Running(); ++i) HandleAvailable(&lcm, 1);
  ASSERT_EQ(sim.Wait(10), 0) << ReadFile(log);
  EXPECT_NE(ReadFile(log).find("sim_bridge: viewer: "), std::string::npos) << ReadFile(log);
  const long pixels = static_cast<long>(image.width) * image.height;
  std::printf("screenshot %s: %dx%d; back pad %ld px at (%.0f, %.0f), front pad %ld px at (%.0f, %.0f), "
              "Cassie %ld px at (%.0f, %.0f) spanning y %d..%d\n",
              png.c_str(), image.width, image.height, r.back_pad.count, r.back_pad.cx(), r.back_pad.cy(),
              r.front_pad.count, r.front_pad.cx(), r.front_pad.cy(), r.cassie.count, r.cassie.cx(), r.cassie.cy(),
              r.cassie.min_y, r.cassie.max_y);
  // Both pads and Cassie are in view, each a visible patch of the frame.
  ASSERT_GT(r.back_pad.count, pixels / 2000) << png;
  ASSERT_GT(r.front_pad.count, pixels / 2000) << png;
  ASSERT_GT(r.cassie.count, pixels / 200) << png;  // measured: 8721 of 1024000 pixels
  // The camera follows the board: the pads sit near the middle of the window.
  const double board_x = 0.5 * (r.back_pad.cx() + r.front_pad.cx());
  const double board_y = 0.5 * (r.back_pad.cy() + r.front_pad.cy());
  EXPECT_NEAR(board_x, 0.5 * image.width, 0.25 * image.width);
  EXPECT_NEAR(board_y, 0.5 * image.height, 0.35 * image.height);
  // Cassie stands on the board: her body is above the pads (smaller y is higher), and her lowest pixels (the feet)
  // reach down to them, between and around the two pads.
  EXPECT_LT(r.cassie.cy(), board_y - 0.05 * image.height);
  EXPECT_LT(r.cassie.min_y, board_y - 0.2 * image.height);
  EXPECT_GT(r.cassie.max_y, std::min(r.back_pad.min_y, r.front_pad.min_y) - 0.03 * image.height);
  EXPECT_LT(r.cassie.min_x, std::max(r.back_pad.cx(), r.front_pad.cx()));
  EXPECT_GT(r.cassie.max_x, std::min(r.back_pad.cx(), r.front_pad.cx()));
}

}  // namespace
}  // namespace csb
