#include "csb/snakeboard/gait.h"

#include <cmath>

#include <gtest/gtest.h>

namespace csb::snakeboard {
namespace {

TEST(Gait, DerivativesMatchFiniteDifferences) {
  const Sinusoid s{0.7, 1.3, 0.4, -0.1};
  const double h = 1e-5;
  for (double t : {0.0, 0.9, 4.2}) {
    EXPECT_NEAR(s.Rate(t), (s.Value(t + h) - s.Value(t - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(s.Accel(t), (s.Rate(t + h) - s.Rate(t - h)) / (2 * h), 1e-8);
  }
  EXPECT_NEAR(s.Value(0.0), -0.1 + 0.7 * std::sin(0.4), 1e-15);
}

TEST(Gait, PresetsFollowTableTwo) {
  struct Expected {
    GaitPreset preset;
    double a, w_psi, w_pads;
  };
  for (const Expected& e : {Expected{GaitPreset::kDrive, 0.3, 1.0, 1.0}, Expected{GaitPreset::kParking, 1.0, 3.0, 2.0},
                            Expected{GaitPreset::kRotate, 1.0, 2.0, 1.0}}) {
    const SinusoidalGait g = PresetGait(e.preset);
    EXPECT_EQ(g.inputs[kInputPsi].amplitude, e.a) << GaitPresetName(e.preset);
    EXPECT_EQ(g.inputs[kInputPhiB].amplitude, e.a);
    EXPECT_EQ(g.inputs[kInputPhiF].amplitude, -e.a);  // a_3 = -a_2
    EXPECT_EQ(g.inputs[kInputPsi].frequency, e.w_psi);
    EXPECT_EQ(g.inputs[kInputPhiB].frequency, e.w_pads);
    EXPECT_EQ(g.inputs[kInputPhiF].frequency, e.w_pads);
  }
  const SinusoidalGait literature = PresetGait(GaitPreset::kDriveLiterature);
  EXPECT_EQ(literature.inputs[kInputPsi].amplitude, 0.7);
  EXPECT_EQ(literature.inputs[kInputPhiB].amplitude, -0.3);
  EXPECT_EQ(literature.inputs[kInputPhiF].amplitude, 0.3);
  // Pads in antiphase with each other, in phase with the rotor.
  EXPECT_NEAR(literature.Shape(0.7).value[kInputPhiB], -literature.Shape(0.7).value[kInputPhiF], 1e-15);
}

TEST(Gait, PresetNamesRoundTrip) {
  for (GaitPreset p : {GaitPreset::kDrive, GaitPreset::kParking, GaitPreset::kRotate, GaitPreset::kDriveLiterature}) {
    ASSERT_TRUE(ParseGaitPreset(GaitPresetName(p)).has_value());
    EXPECT_EQ(*ParseGaitPreset(GaitPresetName(p)), p);
  }
  EXPECT_FALSE(ParseGaitPreset("walk").has_value());
}

TEST(Gait, TorqueAndShapeViewsUseTheSameNumbers) {
  const SinusoidalGait g = PresetGait(GaitPreset::kParking);
  EXPECT_EQ(g.Torque(1.1), g.Shape(1.1).value);
}

}  // namespace
}  // namespace csb::snakeboard
