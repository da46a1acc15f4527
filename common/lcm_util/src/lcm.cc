#include "csb/lcm_util/lcm.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <csb/monotonic_clock.h>

namespace csb {
namespace {

// Every csb::Lcm of the process is created and destroyed under this lock, so that no other handle opens a
// descriptor between a self test's close and its placeholder.
std::mutex& HandleLifecycleMutex() {
  static std::mutex mutex;
  return mutex;
}

bool IsFree(int fd) { return fcntl(fd, F_GETFD) == -1 && errno == EBADF; }

// The self test's socket is the last of the four descriptors the receive setup opens (the thread's pipe, the
// internal port's socket, the self test's socket), each at the lowest free number.
constexpr int kSetupDescriptors = 4;

std::array<int, kSetupDescriptors> LowestFree() {
  std::array<int, kSetupDescriptors> out{};
  int found = 0;
  for (int fd = 0; found < kSetupDescriptors; ++fd) {
    if (IsFree(fd)) out[found++] = fd;
  }
  return out;
}

// The lines lcm_mpudpm.c prints for the races of csb/lcm_util/lcm.h, and nothing else: the teardown's write to
// the closed pipe, and a receive thread's recvmsg() or select() on the number the self test closed.
bool IsKnownRaceLine(const std::string& line) {
  if (line.find("thread_msg_pipe write: cancel_select: Bad file descriptor") != std::string::npos) return true;
  return line.rfind("udp_read_packet -- ", 0) == 0 && line.find("Bad file descriptor") != std::string::npos;
}

void WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<size_t>(n);
  }
}

std::vector<long> TaskIds() {
  std::vector<long> ids;
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return ids;
  while (const dirent* entry = readdir(dir)) {
    char* end = nullptr;
    const long id = std::strtol(entry->d_name, &end, 10);
    if (end != entry->d_name && *end == '\0') ids.push_back(id);
  }
  closedir(dir);
  return ids;
}

enum class ThreadState { kInSelect, kElsewhere, kUnknown };

// Whether thread `id` of this process is blocked in select() or pselect6(): the first field of
// /proc/self/task/ID/syscall, which reads "running" while it runs. kUnknown: the file cannot be read at all.
ThreadState StateOf(long id) {
  std::ifstream in("/proc/self/task/" + std::to_string(id) + "/syscall");
  if (!in) return ThreadState::kUnknown;
  long number = -1;
  if (!(in >> number)) return ThreadState::kElsewhere;
#ifdef SYS_select
  if (number == SYS_select) return ThreadState::kInSelect;
#endif
  return number == SYS_pselect6 ? ThreadState::kInSelect : ThreadState::kElsewhere;
}

// Waits, at most `timeout_us`, until a thread the process did not have before (`before`) sleeps in select(): LCM's
// receive thread back in its loop, past any recvmsg() it began before the placeholders were in. Returns at once
// where /proc cannot say (no task list, an unreadable syscall file): the rare race line is then let through.
void AwaitNewThreadInSelect(const std::vector<long>& before, int64_t timeout_us) {
  if (before.empty()) return;
  const int64_t end = MonotonicMicros() + timeout_us;
  while (MonotonicMicros() < end) {
    for (long id : TaskIds()) {
      bool known = false;
      for (long old : before) known = known || old == id;
      if (known) continue;
      const ThreadState state = StateOf(id);
      if (state != ThreadState::kElsewhere) return;
    }
    const timespec pause{0, 200000};
    nanosleep(&pause, nullptr);
  }
}

}  // namespace

namespace detail {

void StderrDiversion::Begin() {
  if (saved_ >= 0) return;
  std::array<int, 2> p{-1, -1};
  if (pipe2(p.data(), O_CLOEXEC | O_NONBLOCK) != 0) return;
  std::fflush(stderr);
  saved_ = dup(STDERR_FILENO);
  if (saved_ < 0 || dup2(p[1], STDERR_FILENO) < 0) {
    if (saved_ >= 0) close(saved_);
    saved_ = -1;
    close(p[0]);
    close(p[1]);
    return;
  }
  close(p[1]);
  pipe_ = p[0];
}

void StderrDiversion::Restore() {
  if (saved_ < 0) return;
  std::fflush(stderr);
  dup2(saved_, STDERR_FILENO);
  close(saved_);
  saved_ = -1;
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = read(pipe_, buffer, sizeof(buffer))) > 0) text.append(buffer, static_cast<size_t>(n));
  close(pipe_);
  pipe_ = -1;
  std::cerr.clear();  // a write that met a full pipe (it does not block) left the stream failed
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    end = end == std::string::npos ? text.size() : end + 1;
    if (!IsKnownRaceLine(text.substr(start, end - start))) WriteAll(STDERR_FILENO, text.data() + start, end - start);
    start = end;
  }
}

LcmReceiveGuard::LcmReceiveGuard() : lock_(HandleLifecycleMutex()) {}

LcmReceiveGuard::~LcmReceiveGuard() {
  teardown_stderr_.Restore();
  // lcm_destroy() has joined the receive thread: nothing reads the placeholders any more.
  for (int fd : placeholders_) close(fd);
}

}  // namespace detail

Lcm::Lcm(const std::string& url) : lcm::LCM(url) {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  const std::string resolved = !url.empty() ? url : (env != nullptr ? env : "");
  multi_port_ = resolved.rfind("mpudpm", 0) == 0;
  if (multi_port_ && good()) {
    detail::StderrDiversion setup_stderr;
    setup_stderr.Begin();
    const std::array<int, kSetupDescriptors> before = LowestFree();
    const std::vector<long> threads_before = TaskIds();
    const int receive_fd = getFileno();  // starts the receive thread and runs the self test (setup_recv_parts)
    for (int fd : before) {
      if (!IsFree(fd)) continue;
      const int s = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
      if (s < 0) continue;
      if (s == fd) {
        placeholders_.push_back(s);
      } else if (dup3(s, fd, O_CLOEXEC) == fd) {
        placeholders_.push_back(fd);
        close(s);
      } else {
        close(s);
      }
    }
    if (receive_fd >= 0) AwaitNewThreadInSelect(threads_before, 1000000);
    setup_stderr.Restore();
  }
  lock_.unlock();
}

Lcm::~Lcm() {
  lock_.lock();
  if (!multi_port_ || !good()) return;
  // lcm_destroy() runs after this body (the lcm::LCM base), ~LcmReceiveGuard after it.
  teardown_stderr_.Begin();
}

}  // namespace csb
