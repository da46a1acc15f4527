// Rolling resistance of the board's wheels: a dry friction on each wheel's axle equal to Crr times the normal force
// the wheel carried in the last constraint solve times its radius, so that the resisting force at the ground is Crr
// times the wheel's own load. The load moves between the wheels as the rider leans and the board turns or climbs,
// as it does on a real board; being a MuJoCo dry-friction constraint, it holds a board at rest on a slope gentler
// than Crr and never drives a wheel backwards.
//
// Why not MuJoCo's rolling friction (contact condim 6): with the pyramidal cone the contact's normal force is shared
// among the ten pyramid edges of its five friction directions, so only a fraction of it limits the rolling torque
// (measured: Crr 0.005 gave a coast-down deceleration of 0.009 m/s^2 instead of 0.049); and the wheel's rolling
// resistance here stays one joint's figure, identified by the coast-down, whatever cone the scene's contacts use
// (models/cassie.xml: elliptic). A load-independent joint frictionloss would not follow the load.
#pragma once

#include <array>
#include <string>

#include <mujoco/mujoco.h>

namespace csb {

class WheelRollingResistance {
 public:
  static constexpr int kNumWheels = 4;

  // Finds the four wheels (sphere geoms on hinge joints named wheel_{back,front}_{left,right}) and the scene's
  // coefficient (the custom numeric `rolling_resistance`). A scene without wheels binds to nothing and Update
  // does nothing; a scene with some wheels missing, or a coefficient out of [0, 0.1], is an error.
  bool Bind(const mjModel* m, std::string* error);

  bool bound() const { return bound_; }

  // Sets each wheel joint's dry friction from the normal forces of the wheel's contacts in `d` (the last solve) and
  // the coefficient the model holds now (ApplyModelVariation may have changed it). No allocation.
  void Update(mjModel* m, const mjData* d) const;

  // Resisting force at the ground of each wheel, N, as last set (dry friction over radius).
  std::array<double, kNumWheels> ResistingForces(const mjModel* m) const;

 private:
  bool bound_ = false;
  int numeric_adr_ = -1;  // numeric_data index of the coefficient
  std::array<int, kNumWheels> geom_{};
  std::array<int, kNumWheels> dof_{};
  std::array<double, kNumWheels> radius_{};
};

// The scene's rolling resistance Crr (custom numeric `rolling_resistance`); NaN when the scene has none.
double SceneRollingResistance(const mjModel* m);

// Writes Crr into the scene's custom numeric; false with a reason when the scene has none.
bool SetSceneRollingResistance(double crr, mjModel* m, std::string* error);

}  // namespace csb
