// A scene's custom numerics (<custom><numeric name=... data=.../></custom>): the knobs a scene carries for the
// simulation around MuJoCo (the wheels' rolling resistance, the bindings' strength), read and set by name.
#pragma once

#include <mujoco/mujoco.h>

namespace csb {

// Index into numeric_data of the first value of numeric `name`, or -1 when the scene has none (or it is empty).
int SceneNumericAddress(const mjModel* m, const char* name);

// The numeric's first value; NaN when the scene has none.
double SceneNumeric(const mjModel* m, const char* name);

// Writes the numeric's first value; false when the scene has none.
bool SetSceneNumeric(mjModel* m, const char* name, double value);

}  // namespace csb
