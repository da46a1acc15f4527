#include "plot_runner.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace csb::snakeboard {

std::string RunPlotScript(const std::string& python, const std::string& script, const std::string& csv,
                          const std::string& png, double half_length) {
  std::string args[] = {python, script, "--plot-csv", csv, "--png", png, "--l", std::to_string(half_length)};
  char* argv[] = {args[0].data(), args[1].data(), args[2].data(), args[3].data(), args[4].data(),
                  args[5].data(), args[6].data(), args[7].data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv, environ);
  if (spawn_error != 0) return "cannot start " + python + ": " + std::strerror(spawn_error);
  int wait_status = 0;
  while (waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) return std::string("waiting for the plot script: ") + std::strerror(errno);
  }
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
    return "plot script " + script + " failed (exit status " + std::to_string(WEXITSTATUS(wait_status)) + ")";
  }
  return {};
}

}  // namespace csb::snakeboard
