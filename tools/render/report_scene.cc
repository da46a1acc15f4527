#include "report_scene.h"

#include <unistd.h>

#include <exception>

#include <yaml-cpp/yaml.h>

namespace csb::render {

std::string SceneOfReport(const std::string& log_path, std::string* error) {
  const size_t slash = log_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : log_path.substr(0, slash);
  const std::string report = dir + "/metrics.json";
  if (access(report.c_str(), R_OK) != 0) {
    *error = "no " + report + " beside the log to take the run's scene from: pass --scene";
    return "";
  }
  std::string scene;
  try {
    const YAML::Node m = YAML::LoadFile(report);  // JSON is YAML
    if (m["scene_file"] && m["scene_file"].IsScalar()) scene = m["scene_file"].as<std::string>();
  } catch (const std::exception& e) {
    *error = report + ": " + e.what();
    return "";
  }
  if (scene.empty()) {
    *error = report + " names no scene_file (a report older than the runner that records it): pass --scene";
    return "";
  }
  if (access(scene.c_str(), R_OK) != 0) {
    *error = "the run's scene " + scene + " (from " + report + ") is not readable: pass --scene";
    return "";
  }
  return scene;
}

}  // namespace csb::render
