// teleop: drive the stack from a terminal. Arrow keys or WASD change the speed and the turn, space stops, 1 / 2 / 3
// select damping / stand / ride, l toggles lean, q (or Ctrl-C) stands the robot and quits. Publishes
// operator_command_t at 50 Hz (the controller's own input, in simulation as on the robot) and shows a live status
// line. Exit codes: 0 quit, 2 bad flags, 3 LCM.
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <csb/parse_flags.h>
#include <csb/board_state_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/process_status_t.hpp>

#include "csb/channels.h"
#include "csb/lcm_util/checked_subscription.h"
#include "csb/monotonic_clock.h"
#include "csb/sample_clock.h"
#include "status_line.h"
#include "teleop_keys.h"

namespace {

// Raw, unechoed keys while the program runs; the terminal as it was afterwards.
class RawTerminal {
 public:
  RawTerminal() {
    if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }

 private:
  termios saved_{};
  bool active_ = false;
};

class Teleop {
 public:
  Teleop(lcm::LCM* lcm, csb::teleop::TeleopSettings settings) : lcm_(lcm), state_(settings) {
    lcm_->subscribe(csb::channel::kBoardState, &Teleop::OnBoard, this);
    for (const char* process : csb::channel::kStackProcesses)  // by name: heard from the first one (channels.h)
      lcm_->subscribe(std::string(csb::channel::kStatusPrefix) + process, &Teleop::OnStatus, this);
  }

  int Run() {
    const int64_t period_us = 20000;  // 50 Hz
    int64_t next_us = csb::MonotonicMicros(), next_line_us = next_us, last_us = next_us;
    csb::teleop::KeyDecoder decoder;
    bool running = true;
    while (running) {
      pollfd fds[2] = {{STDIN_FILENO, POLLIN, 0}, {lcm_->getFileno(), POLLIN, 0}};
      const int64_t wait_us = next_us - csb::MonotonicMicros();
      if (poll(fds, 2, wait_us > 0 ? static_cast<int>(wait_us / 1000) : 0) < 0) continue;
      if (fds[0].revents & POLLIN) {
        uint8_t bytes[64];
        const ssize_t n = read(STDIN_FILENO, bytes, sizeof bytes);
        if (n == 0) running = false;  // end of input: stand and leave
        for (ssize_t i = 0; i < n && running; ++i) {
          if (const auto key = decoder.Feed(bytes[i])) running = state_.Apply(*key);
        }
      }
      if ((fds[1].revents & POLLIN) && lcm_->handleTimeout(0) < 0) return 3;
      const int64_t now_us = csb::MonotonicMicros();
      if (now_us >= next_us || !running) {
        // Nothing before the estimator's first board state: no clock to stamp the command with.
        if (const std::optional<int64_t> utime = clock_.Now(now_us)) {
          Publish(state_.Command(*utime, (now_us - last_us) * 1e-6, board_));
        }
        last_us = now_us;
        next_us += period_us;
        if (next_us < now_us) next_us = now_us + period_us;
      }
      if (now_us >= next_line_us) {
        std::printf("\r\033[K%s", status_.Line(state_, now_us).c_str());
        std::fflush(stdout);
        next_line_us = now_us + 100000;
      }
    }
    if (const std::optional<int64_t> utime = clock_.Now(csb::MonotonicMicros())) {
      csb::operator_command_t stand = state_.Command(*utime, 0.0, board_);
      stand.mode = csb::operator_command_t::MODE_STAND;
      Publish(stand);
      std::printf("\r\033[Kteleop: stand sent, leaving\n");
    } else {
      std::printf("\r\033[Kteleop: no board state came, nothing sent, leaving\n");
    }
    return 0;
  }

 private:
  void OnBoard(const lcm::ReceiveBuffer*, const std::string&, const csb::board_state_t* msg) {
    board_ = csb::BoardPose{msg->x, msg->y, msg->theta};
    clock_.OnSample(msg->utime, csb::MonotonicMicros());
    status_.OnBoard(*msg);
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    csb::process_status_t status;
    if (!csb::CheckedDecode(rbuf->data, static_cast<int>(rbuf->data_size), &status)) return;  // malformed: ignored
    status_.OnStatus(status, csb::MonotonicMicros());
  }
  void Publish(const csb::operator_command_t& command) { lcm_->publish(csb::channel::kOperatorCommand, &command); }

  lcm::LCM* lcm_;
  csb::teleop::TeleopState state_;
  csb::teleop::StatusBoard status_;
  std::optional<csb::BoardPose> board_;
  csb::SampleClock clock_;  // the estimator's, which the controller judges a command by
};

}  // namespace

int main(int argc, char** argv) {
  std::string lcm_url = csb::channel::kDefaultLcmUrl;
  csb::teleop::TeleopSettings settings;
  CLI::App app{"teleop: ride from the keyboard (arrows/WASD, space stop, 1 damping, 2 stand, 3 ride, l lean, q quit)"};
  app.add_option("--lcm-url", lcm_url, "LCM URL")->capture_default_str();
  app.add_option("--max-speed", settings.max_speed, "m/s")->capture_default_str()->check(CLI::Range(0.0, 1.5));
  app.add_option("--speed-step", settings.speed_step, "m/s per key press")->capture_default_str()
      ->check(CLI::Range(0.01, 0.5));
  bool heading_only = false;
  app.add_flag("--heading-only", heading_only,
               "with no turn, ride on the heading alone instead of holding a straight course through the board");
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  settings.hold_course = !heading_only;
  csb::Lcm lcm(lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "teleop: cannot open LCM at '%s'\n", lcm_url.c_str());
    return 3;
  }
  std::printf("teleop: arrows/WASD speed and turn, space stop, 1 damping, 2 stand, 3 ride, l lean, q quit\n");
  RawTerminal terminal;
  Teleop teleop(&lcm, settings);
  return teleop.Run();
}
