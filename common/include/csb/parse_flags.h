// One way for every process to read its command line: --help prints and exits 0, a flag that cannot be parsed
// prints CLI11's message and exits 2, the stack's code for bad flags (CLI11's own codes start at 100 and say
// nothing to a supervisor that knows 0/2/3/4).
#pragma once

#include <CLI/CLI.hpp>

#include "csb/exit_codes.h"

namespace csb {

// Returns -1 when the process goes on, else the exit code for main to return:
//   if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
inline int ParseFlags(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadConfiguration;
  }
  return -1;
}

}  // namespace csb
