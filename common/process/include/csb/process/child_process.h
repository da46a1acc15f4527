// Starts a binary of the stack as a child process (scenario runner, integration tests) and always reaps it.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace csb::process {

class ChildProcess {
 public:
  // Starts argv[0] with the arguments; stderr and stdout go to `log_path` when given.
  explicit ChildProcess(const std::vector<std::string>& argv, const std::string& log_path = "");
  ~ChildProcess();  // kills (SIGKILL) and reaps a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // True when argv[0] was executed; false when fork or execv failed (exec_error() then says why).
  bool started() const { return started_; }
  // errno of the failed execv (e.g. ENOENT), 0 when it succeeded.
  int exec_error() const { return exec_errno_; }
  bool Running();
  // Waits up to timeout_s; returns the exit code, 128 + signal if killed by one, or -1 on timeout.
  int Wait(double timeout_s);
  void Signal(int sig);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
  bool reaped_ = false;
  bool started_ = false;
  int exec_errno_ = 0;
};

// Reads a whole text file (e.g. a child's log), empty if missing.
std::string ReadFile(const std::string& path);

}  // namespace csb::process
