// The scene a logged run simulated: the scenario runner records it in metrics.json beside the run's log.
#pragma once

#include <string>

namespace csb::render {

// The scene_file of the metrics.json in the log's directory. Empty, with `error` set, when there is no report
// there, it names no scene, or the scene file is gone.
std::string SceneOfReport(const std::string& log_path, std::string* error);

}  // namespace csb::render
