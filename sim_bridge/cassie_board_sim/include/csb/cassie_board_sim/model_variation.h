// Changes to the loaded scene for parameter sweeps: the friction between the feet and the pads, the board's mass, the
// wheels' rolling resistance and the slope of the ground. Applied once, before the standing pose is solved; never during a run.
#pragma once

#include <cmath>
#include <string>

#include <mujoco/mujoco.h>

namespace csb {

struct ModelVariation {
  double pad_friction = -1;  // sliding friction of the foot-pad contacts; < 0: as in the scene
  double board_mass = -1;    // kg, the board with its pads and wheels; < 0: as in the scene
  // rad: the geom `ground` (a plane through the origin) tilted about world x, so that it rises along +y, the board's
  // initial heading (positive: the board starts uphill). NaN: as in the scene.
  double slope = std::nan("");
  // Rolling resistance Crr of the wheels, a fraction of each wheel's load (wheel_rolling_resistance.h). NaN: as in
  // the scene (0.005).
  double rolling_resistance = std::nan("");
};

// Mass of the body `board` and everything below it, kg (0 when the scene has no board).
double BoardMass(const mjModel* m);

// Applies the variation to `m` (and its constants through `d`). False with a reason when a value is out of range
// (friction in (0, 3], board mass in (0, 50] kg, |slope| <= 0.2 rad, rolling resistance in [0, 0.1]) or the scene
// lacks the pads, the foot contact points, the rolling-resistance numeric or the ground plane.
bool ApplyModelVariation(const ModelVariation& v, mjModel* m, mjData* d, std::string* error);

}  // namespace csb
