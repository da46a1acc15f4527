#include "scene_builder.h"

#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace csb {

bool ParseSceneObstacles(const std::string& text, std::vector<SceneObstacle>* out, std::string* error) {
  out->clear();
  std::stringstream entries(text);
  for (std::string entry; std::getline(entries, entry, ';');) {
    if (entry.empty()) continue;
    SceneObstacle o;
    char tail = 0;
    if (std::sscanf(entry.c_str(), "%lf,%lf,%lf%c", &o.x, &o.y, &o.radius, &tail) != 3 || !std::isfinite(o.x) ||
        !std::isfinite(o.y) || !std::isfinite(o.radius)) {
      *error = "obstacle '" + entry + "' is not X,Y,RADIUS (finite, m)";
      return false;
    }
    if (!(o.radius > 0)) {
      *error = "obstacle '" + entry + "' has a radius <= 0";
      return false;
    }
    out->push_back(o);
  }
  return true;
}

bool WriteSceneWithObstacles(const std::string& base_path, const std::vector<SceneObstacle>& obstacles, double slope,
                             const std::string& out_path, std::string* error) {
  std::ifstream in(base_path);
  if (!in) {
    *error = "cannot read the scene '" + base_path + "'";
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string xml = buffer.str();
  // MuJoCo 2.2 joins every include to the main file's directory, absolute or not: the base's includes become
  // paths relative to where the scene is written, through the root.
  char base_real[PATH_MAX], out_dir_real[PATH_MAX];
  const size_t out_slash = out_path.find_last_of('/');
  const std::string out_dir = out_slash == std::string::npos ? "." : out_path.substr(0, out_slash + 1);
  if (!realpath(base_path.c_str(), base_real) || !realpath(out_dir.c_str(), out_dir_real)) {
    *error = "cannot resolve the scene '" + base_path + "' or the directory of '" + out_path + "'";
    return false;
  }
  const std::string base_abs = base_real;
  std::string dir;
  for (const char* c = out_dir_real; *c; ++c)
    if (*c == '/' && c[1] != '\0') dir += "../";
  if (std::string(out_dir_real) == "/") dir.clear();
  dir += base_abs.substr(1, base_abs.find_last_of('/'));
  const std::string key = "<include file=\"";
  for (size_t at = xml.find(key); at != std::string::npos; at = xml.find(key, at + key.size())) {
    const size_t name = at + key.size();
    if (xml.compare(name, 1, "/") != 0) xml.insert(name, dir);
  }
  const size_t end = xml.find("</worldbody>");
  if (end == std::string::npos) {
    *error = "the scene '" + base_path + "' has no <worldbody> to put the obstacles in";
    return false;
  }
  std::ostringstream geoms;
  geoms.precision(9);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const SceneObstacle& o = obstacles[i];
    // The ground through the origin tilted about x: its height at y is y tan(slope); the centre sits r along
    // its normal.
    const double z = o.y * std::tan(slope) + o.radius / std::cos(slope);
    geoms << "    <geom name=\"obstacle_" << i + 1 << "\" type=\"sphere\" size=\"" << o.radius << "\" pos=\"" << o.x
          << " " << o.y << " " << z << "\" rgba=\"0.85 0.2 0.2 1\"/>\n";
  }
  xml.insert(end, geoms.str());
  std::ofstream out(out_path);
  out << xml;
  if (!out) {
    *error = "cannot write the scene '" + out_path + "'";
    return false;
  }
  return true;
}

}  // namespace csb
