// The scenario's report directory: a run never mixes its files with an earlier run's.
#pragma once

#include <string>

namespace csb::scenario {

// Creates `dir` (and its parents) when missing. An existing directory that holds anything is refused, unless
// `overwrite`: then the files a run writes (metrics, time series, logs, the LCM log, configs, figures) are removed
// first, and anything else is left alone. Returns false with `error` set when the directory cannot be used.
bool PrepareReportDirectory(const std::string& dir, bool overwrite, std::string* error);

// The last non-empty line of a process's log (what it said before it stopped; the flag parser's "Run with --help"
// hint skipped), empty when there is none.
std::string LastLogLine(const std::string& path);

}  // namespace csb::scenario
