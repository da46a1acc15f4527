#include "report_directory.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>

namespace csb::scenario {
namespace {

namespace fs = std::filesystem;

// Files the runner and the plot script write into a report; nothing else is removed by --overwrite.
bool IsReportFile(const fs::path& p) {
  static const std::set<std::string> names = {
      "metrics.json", "timeseries.csv", "controller.yaml", "fault_proxy.json", "run.lcmlog", "plot.log",
      "sim_bridge.log", "controller.log", "estimator.log", "fault_proxy.log", "lcm-logger.log", "scene.xml",
      "path.csv", "latency_histogram.csv"};
  static const std::set<std::string> figure_extensions = {".png", ".pdf", ".svg"};
  return names.count(p.filename().string()) > 0 || figure_extensions.count(p.extension().string()) > 0;
}

}  // namespace

bool PrepareReportDirectory(const std::string& dir, bool overwrite, std::string* error) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    if (!fs::create_directories(dir, ec)) {
      *error = "cannot create the report directory '" + dir + "': " + ec.message();
      return false;
    }
    return true;
  }
  if (!fs::is_directory(dir, ec)) {
    *error = "'" + dir + "' exists and is not a directory";
    return false;
  }
  if (fs::is_empty(dir, ec)) return true;
  if (!overwrite) {
    *error = "the report directory '" + dir + "' is not empty: choose another --out, or --overwrite to replace it";
    return false;
  }
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && IsReportFile(e.path()) && !fs::remove(e.path(), ec)) {
      *error = "cannot remove '" + e.path().string() + "': " + ec.message();
      return false;
    }
  }
  if (ec) {
    *error = "cannot read '" + dir + "': " + ec.message();
    return false;
  }
  return true;
}

std::string LastLogLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line.rfind("Run with --help", 0) == 0) continue;  // the flag parser's hint after its error line
    last = line;
  }
  return last;
}

}  // namespace csb::scenario
