// Bindings that hold each foot to its pad, as human snakeboards have: a point binding at the foot's origin (MuJoCo
// weld with torquescale 0, models/bindings.xml), engaged at the standing pose, that transmits any force up to a
// stated strength and breaks (stays released) when the force it carries exceeds it for kBreakSteps steps in a row.
// The scene carries the two welds inactive and the strength as the custom numeric `binding_strength` (N; 0: no
// bindings, the paper's friction contact).
//
// With bindings the foot's toe and heel contacts with the pad still carry the compression and the moments; the
// binding carries what friction could not: pull, and shear beyond mu times the load. Why a point and not a full
// weld: the full weld also took the moments the balance controller's point-contact model leaves to the feet, and
// with the controller's first torques the rider fell in 65 ms. A weld given a torquescale above 0 in the scene is
// also held to a torque strength, the force strength times kLeverArm.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <mujoco/mujoco.h>

namespace csb {

class FootBindings {
 public:
  static constexpr int kNumBindings = 2;       // front pad - left foot, back pad - right foot
  static constexpr double kLeverArm = 0.08;    // m: torque strength = force strength x this
  static constexpr int kBreakSteps = 10;       // 5 ms at 2 kHz: a solver transient does not break a binding

  // Finds the welds `binding_front` and `binding_back` and the numeric `binding_strength`. A scene with neither
  // binds to nothing (never engages); one with a weld but no strength, or a strength out of [0, 1e4], is an error.
  bool Bind(const mjModel* m, std::string* error);

  // With a strength > 0: sets each weld's reference to the present pose of the foot on its pad (mj_forward must
  // have run on `d`) and activates it. With strength 0 deactivates them. Resets the release counts.
  void Engage(mjModel* m, const mjData* d);

  // Deactivates both welds (a reset: the stance is solved free of them).
  void Release(mjModel* m);

  // After a step (mj_step2): the force and torque each engaged binding carried in that solve; a binding past its
  // strength for kBreakSteps steps is released. No allocation.
  void Update(mjModel* m, const mjData* d);

  bool engaged(int i) const { return engaged_[i]; }
  double strength() const { return strength_; }
  int64_t releases() const { return releases_; }
  // Largest force (N) and torque (N m) any binding carried since Engage.
  double peak_force() const { return peak_force_; }
  double peak_torque() const { return peak_torque_; }

 private:
  bool bound_ = false;
  int numeric_adr_ = -1;
  std::array<int, kNumBindings> eq_{-1, -1};
  std::array<bool, kNumBindings> engaged_{};
  std::array<int, kNumBindings> over_steps_{};
  double strength_ = 0.0;
  int64_t releases_ = 0;
  double peak_force_ = 0.0, peak_torque_ = 0.0;
};

// The scene's binding strength (custom numeric `binding_strength`, N); NaN when the scene has none.
double SceneBindingStrength(const mjModel* m);

// Writes the strength into the scene's numeric; false with a reason when the scene has no bindings.
bool SetSceneBindingStrength(double newtons, mjModel* m, std::string* error);

}  // namespace csb
