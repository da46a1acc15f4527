// The scene a run simulates: a base scene (models/scene_*.xml) plus the spec's obstacles, spheres fixed on the
// ground, written out as one MJCF file (in the run's report directory), so that the positions the metrics judge
// by and the ones the simulation collides with come from one list, and the run can be replayed and rendered.
#pragma once

#include <string>
#include <vector>

namespace csb {

struct SceneObstacle {
  double x = 0, y = 0, radius = 0;  // world m
};

// "X,Y,R;X,Y,R;..." (m). False with the reason for a malformed entry, a non-finite number or a radius <= 0.
bool ParseSceneObstacles(const std::string& text, std::vector<SceneObstacle>* out, std::string* error);

// Writes base_path's scene with the obstacles added to its world body (resting on the ground, which is tilted by
// `slope` about world x as ApplyVariation tilts it) to out_path; the base's includes are made absolute so that
// the file loads from anywhere. False with the reason when the base cannot be read or has no <worldbody>.
bool WriteSceneWithObstacles(const std::string& base_path, const std::vector<SceneObstacle>& obstacles, double slope,
                             const std::string& out_path, std::string* error);

}  // namespace csb
