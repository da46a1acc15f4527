// Bindings that hold each foot to its pad, as human snakeboards have. A foot's binding holds its toe and heel points
// (the foot's two contact points) to the pad with two ball-joint constraints (MuJoCo connects, models/bindings.xml),
// engaged at the standing pose where the points stand: they neither slide on the pad nor lift from it. It transmits
// any force up to a stated strength and breaks for good when one of its points carries more than half of it for
// kBreakSteps steps in a row. The scene carries the constraints inactive and the strength as the custom numeric
// `binding_strength` (N per foot; 0: no bindings, the paper's friction contact).
//
// Why points and not a weld of the whole foot: the contact model of the balance controller is the two points of
// each foot, and a binding of those points only changes their cone (pull, and shear beyond mu times the load). A
// full weld also held the moments the point-contact model leaves free, and the rider fell in 65 ms; one point at the
// foot's origin let the foot pivot about it until toe and heel left the pad.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <mujoco/mujoco.h>

namespace csb {

class FootBindings {
 public:
  static constexpr int kNumFeet = 2;          // front pad - left foot, back pad - right foot
  static constexpr int kPointsPerFoot = 2;    // toe, heel
  static constexpr int kBreakSteps = 10;      // 5 ms at 2 kHz: a solver transient does not break a binding

  // Finds the four connects (binding_{front,back}_{toe,heel}), the foot points they hold (sites
  // {left,right}_{toe,heel}_point) and the numeric `binding_strength`. A scene with none of them binds to nothing
  // (never engages); one with some missing, or a strength out of [0, 1e4], is an error.
  bool Bind(const mjModel* m, std::string* error);

  // With a strength > 0: anchors each connect at its foot point where it stands now (mj_forward must have run on
  // `d`) and activates it. With strength 0 leaves them inactive. Resets the release count and the peak.
  void Engage(mjModel* m, const mjData* d);

  // Deactivates every binding (a reset: the stance is solved free of them).
  void Release(mjModel* m);

  // After a step (mj_step2): the force each engaged point carried in that solve; a foot whose point is past half
  // the strength for kBreakSteps steps is released. No allocation.
  void Update(mjModel* m, const mjData* d);

  bool engaged(int foot) const { return engaged_[foot]; }
  double strength() const { return strength_; }
  int64_t releases() const { return releases_; }  // feet released since Engage
  double peak_force() const { return peak_force_; }  // N, the largest force one point carried since Engage

 private:
  bool bound_ = false;
  int numeric_adr_ = -1;
  std::array<std::array<int, kPointsPerFoot>, kNumFeet> eq_{};
  std::array<std::array<int, kPointsPerFoot>, kNumFeet> site_{};
  std::array<bool, kNumFeet> engaged_{};
  std::array<int, kNumFeet> over_steps_{};
  double strength_ = 0.0;
  int64_t releases_ = 0;
  double peak_force_ = 0.0;
};

// The scene's binding strength (custom numeric `binding_strength`, N per foot); NaN when the scene has none.
double SceneBindingStrength(const mjModel* m);

// Writes the strength into the scene's numeric; false with a reason when the scene has no bindings.
bool SetSceneBindingStrength(double newtons, mjModel* m, std::string* error);

}  // namespace csb
