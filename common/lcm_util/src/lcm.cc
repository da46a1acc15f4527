#include "csb/lcm_util/lcm.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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

// The line lcm_destroy() prints for each socket it unsubscribes after closing the receive thread's pipe.
constexpr const char* kTeardownLine = "thread_msg_pipe write: cancel_select: Bad file descriptor";

void WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<size_t>(n);
  }
}

}  // namespace

namespace detail {

LcmReceiveGuard::LcmReceiveGuard() : lock_(HandleLifecycleMutex()) {}

LcmReceiveGuard::~LcmReceiveGuard() {
  if (saved_stderr_ >= 0) {
    dup2(saved_stderr_, STDERR_FILENO);
    close(saved_stderr_);
    std::string text;
    char buffer[4096];
    ssize_t n = 0;
    while ((n = read(stderr_pipe_, buffer, sizeof(buffer))) > 0) text.append(buffer, static_cast<size_t>(n));
    close(stderr_pipe_);
    size_t start = 0;
    while (start < text.size()) {
      size_t end = text.find('\n', start);
      end = end == std::string::npos ? text.size() : end + 1;
      if (text.substr(start, end - start).find(kTeardownLine) == std::string::npos) {
        WriteAll(STDERR_FILENO, text.data() + start, end - start);
      }
      start = end;
    }
  }
  // lcm_destroy() has joined the receive thread: nothing reads the placeholders any more.
  for (int fd : placeholders_) close(fd);
}

}  // namespace detail

Lcm::Lcm(const std::string& url) : lcm::LCM(url) {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  const std::string resolved = !url.empty() ? url : (env != nullptr ? env : "");
  multi_port_ = resolved.rfind("mpudpm", 0) == 0;
  if (multi_port_ && good()) {
    const std::array<int, kSetupDescriptors> before = LowestFree();
    getFileno();  // starts the receive thread and runs the self test (lcm_mpudpm.c: setup_recv_parts)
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
  }
  lock_.unlock();
}

Lcm::~Lcm() {
  lock_.lock();
  if (!multi_port_ || !good()) return;
  // lcm_destroy() runs after this body (the lcm::LCM base), ~LcmReceiveGuard after it.
  std::array<int, 2> p{-1, -1};
  if (pipe2(p.data(), O_CLOEXEC | O_NONBLOCK) != 0) return;
  std::fflush(stderr);
  saved_stderr_ = dup(STDERR_FILENO);
  if (saved_stderr_ < 0 || dup2(p[1], STDERR_FILENO) < 0) {
    if (saved_stderr_ >= 0) close(saved_stderr_);
    saved_stderr_ = -1;
    close(p[0]);
    close(p[1]);
    return;
  }
  close(p[1]);
  stderr_pipe_ = p[0];
}

}  // namespace csb
