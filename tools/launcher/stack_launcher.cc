#include "stack_launcher.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>

#include <csb/operator_command_t.hpp>

#include "csb/channels.h"
#include "csb/lcm_util/checked_subscription.h"
#include "csb/monotonic_clock.h"

namespace csb::launch {
namespace {

constexpr int64_t kSilenceStopUs = 3000000;  // a heartbeat silent this long stops the stack

void Say(const std::string& text) {
  std::fprintf(stderr, "launch: %s\n", text.c_str());
}

}  // namespace

StackLauncher::StackLauncher(lcm::LCM* lcm, std::vector<ProcessSpec> plan, std::string run_dir)
    : lcm_(lcm), plan_(std::move(plan)), run_dir_(std::move(run_dir)) {
  for (const char* process : channel::kStackProcesses)  // by name, as kStackProcesses says why
    lcm_->subscribe(std::string(channel::kStatusPrefix) + process, &StackLauncher::OnStatus, this);
  lcm_->subscribe(channel::kRobotOutput, &StackLauncher::OnRobotOutput, this);
}

StackLauncher::~StackLauncher() { StopAll(); }

void StackLauncher::OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  process_status_t status;
  if (CheckedDecode(rbuf->data, static_cast<int>(rbuf->data_size), &status)) watch_.OnStatus(status, MonotonicMicros());
}

void StackLauncher::OnRobotOutput(const lcm::ReceiveBuffer*, const std::string&, const robot_output_t* msg) {
  robot_clock_.OnSample(msg->utime, MonotonicMicros());
}

void StackLauncher::Pump(int timeout_ms) {
  const int64_t end = MonotonicMicros() + timeout_ms * 1000;
  do {
    const int64_t left_ms = (end - MonotonicMicros()) / 1000;
    lcm_->handleTimeout(static_cast<int>(left_ms > 0 ? left_ms : 0));
  } while (MonotonicMicros() < end);
}

void StackLauncher::Report() {
  for (const HeartbeatEvent& e : watch_.Poll(MonotonicMicros())) Say(e.text);
}

std::string StackLauncher::LastLogLine(const std::string& name) const {
  const std::string log = process::ReadFile(run_dir_ + "/" + name + ".log");
  size_t end = log.find_last_not_of("\n ");
  if (end == std::string::npos) return "(empty log)";
  const size_t begin = log.rfind('\n', end);
  return log.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

bool StackLauncher::StartAll(const volatile std::sig_atomic_t* stop, int* code) {
  for (const ProcessSpec& spec : plan_) {
    Say("starting " + spec.name + " (log " + run_dir_ + "/" + spec.name + ".log)");
    running_.push_back({spec, std::make_unique<process::ChildProcess>(spec.argv, run_dir_ + "/" + spec.name + ".log")});
    process::ChildProcess& child = *running_.back().child;
    if (spec.heartbeat) watch_.Expect(spec.name, MonotonicMicros());
    // The next process starts once this one is heard (its inputs are then there), or after the grace time.
    const int64_t deadline = MonotonicMicros() + (spec.heartbeat ? 5000000 : 300000);
    bool heard = !spec.heartbeat;
    while (MonotonicMicros() < deadline && !*stop) {
      Pump(50);
      if (!child.Running()) {
        Say(spec.name + " exited at start with " + std::to_string(child.Wait(0)) + ": " + LastLogLine(spec.name));
        *code = 3;
        return false;
      }
      for (const HeartbeatEvent& e : watch_.Poll(MonotonicMicros())) {
        Say(e.text);
        if (e.process == spec.name && !e.silent) heard = true;
      }
      if (heard && spec.heartbeat) break;
    }
    if (*stop) return false;
    if (!heard) Say(spec.name + ": no heartbeat yet; starting the next process anyway");
  }
  Say("all started; Ctrl-C stops the stack (the controller to damping first)");
  return true;
}

int StackLauncher::Run(const volatile std::sig_atomic_t* stop) {
  int code = 0;
  if (StartAll(stop, &code)) {
    int64_t silent_since = -1;
    while (!*stop && code == 0) {
      Pump(100);
      Report();
      for (const Running& r : running_) {
        if (!r.child->Running()) {
          Say(r.spec.name + " exited with " + std::to_string(r.child->Wait(0)) + ": " + LastLogLine(r.spec.name));
          code = 3;
          break;
        }
      }
      const int64_t now = MonotonicMicros();
      silent_since = watch_.AnySilent() ? (silent_since < 0 ? now : silent_since) : -1;
      if (code == 0 && silent_since >= 0 && now - silent_since > kSilenceStopUs) {
        Say("a heartbeat has been silent for 3 s: stopping");
        code = 4;
      }
    }
  }
  StopAll();
  return code;
}

// The controller is told to damp before anything it needs goes away; it keeps answering the robot meanwhile.
// GCC 12 at -O3 inlines LCM's encoder of this message's (empty) path arrays into a buffer it sized for the fixed
// fields and warns about the loop it can prove is never entered; the encoder checks the length at run time.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
void StackLauncher::CommandDamping(double seconds) {
  const int64_t end = MonotonicMicros() + static_cast<int64_t>(seconds * 1e6);
  while (MonotonicMicros() < end) {
    operator_command_t damping{};
    const int64_t now = MonotonicMicros();
    damping.utime = robot_clock_.Now(now).value_or(now);  // before any robot sample: the launcher's own clock
    damping.mode = operator_command_t::MODE_DAMPING;
    damping.num_path_points = 0;
    lcm_->publish(channel::kOperatorCommand, &damping);
    Pump(20);
  }
}
#pragma GCC diagnostic pop

void StackLauncher::StopAll() {
  if (running_.empty()) return;
  auto stop_one = [this](Running& r) {
    if (!r.child->Running()) return;
    r.child->Signal(SIGTERM);
    if (r.child->Wait(3.0) < 0) {
      Say(r.spec.name + " did not stop in 3 s: killed");
      r.child->Signal(SIGKILL);
      r.child->Wait(1.0);
    }
    Say("stopped " + r.spec.name);
  };
  // The operator goes first, so that nothing contradicts the damping that follows.
  for (Running& r : running_) {
    if (r.spec.name == "operator") stop_one(r);
  }
  for (const Running& r : running_) {
    if (r.spec.name == "controller" && r.child->Running()) {
      Say("controller to damping");
      CommandDamping(0.5);
    }
  }
  for (auto it = running_.rbegin(); it != running_.rend(); ++it) stop_one(*it);
  running_.clear();
}

}  // namespace csb::launch
