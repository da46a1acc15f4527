// A temporary file or directory name unique to this test process: gtest's temporary directory, the name the test
// gives, the process id. Two test binaries (or two checkouts' runs) on one machine never share a name, so none can
// rewrite another's file mid-read, as a fixed name could.
#pragma once

#include <unistd.h>

#include <cctype>
#include <string>

#include <gtest/gtest.h>

namespace csb::test {

// <TempDir>/<name>_<pid>, the name's extension kept last: "model.xml" -> <TempDir>/model_<pid>.xml. An extension
// starts at the name's last dot followed by a letter ("run_0.5" has none).
inline std::string TempPath(const std::string& name) {
  std::string dir = ::testing::TempDir();
  if (!dir.empty() && dir.back() != '/') dir += '/';
  const size_t dot = name.find_last_of('.');
  const bool extension = dot != std::string::npos && dot > 0 && dot + 1 < name.size() &&
                         std::isalpha(static_cast<unsigned char>(name[dot + 1]));
  const std::string pid = "_" + std::to_string(::getpid());
  return extension ? dir + name.substr(0, dot) + pid + name.substr(dot) : dir + name + pid;
}

}  // namespace csb::test
