#include "sim_flags.h"

#include <cmath>

#include <gtest/gtest.h>

namespace csb::snakeboard {
namespace {

TEST(SimFlags, ExplicitValuesOverrideThePreset) {
  SimFlags flags;
  flags.gait = "parking";
  flags.frequency = "4,2,2";
  flags.phase = "0,0.5,0.5";
  flags.initial = "1,2,0.5,0,0,0";
  flags.params.m = 7.5;
  SimulationConfig config;
  ASSERT_EQ(BuildSimulationConfig(flags, &config), "");
  EXPECT_EQ(config.gait.inputs[kInputPsi].amplitude, 1.0);   // from the preset
  EXPECT_EQ(config.gait.inputs[kInputPsi].frequency, 4.0);   // overridden
  EXPECT_EQ(config.gait.inputs[kInputPhiF].phase, 0.5);
  EXPECT_EQ(config.initial[kY], 2.0);
  EXPECT_EQ(config.params.m, 7.5);
  EXPECT_EQ(config.mode, InputMode::kShape);
}

TEST(SimFlags, BadValuesGetAClearError) {
  const auto error = [](void (*edit)(SimFlags*)) {
    SimFlags flags;
    edit(&flags);
    SimulationConfig config;
    return BuildSimulationConfig(flags, &config);
  };
  EXPECT_NE(error([](SimFlags* f) { f->amplitude = "1,2"; }).find("expected 3"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->amplitude = "1,2,3,4"; }).find("expected 3"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->phase = "0,nan,0"; }).find("not a finite number"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->initial = "0,0,0,0,0,"; }).find("--initial"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->gait = "walk"; }).find("unknown gait"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->input = "force"; }).find("--input"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->dt = 0.0; }).find("dt"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->dt = NAN; }).find("dt"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->params.J = 0.0; }).find("J"), std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->params.rolling_resistance = -0.001; }).find("rolling_resistance"),
            std::string::npos);
  EXPECT_NE(error([](SimFlags* f) { f->params.rolling_damping = INFINITY; }).find("rolling_damping"),
            std::string::npos);
  EXPECT_NE(error([](SimFlags* f) {
              f->amplitude = "0,1.5707963267948966,-1.5707963267948966";
              f->phase = "0,1.5707963267948966,1.5707963267948966";
            }).find("singular"),
            std::string::npos);
}

TEST(SimFlags, SummaryLineNamesTheThreeNumbers) {
  SimulationSummary summary;
  summary.displacement = Vector2(1.5, -0.25);
  summary.rotation = 0.125;
  summary.worst_residual = 3e-17;
  const std::string line = SummaryLine(summary);
  EXPECT_NE(line.find("displacement (1.5000, -0.2500)"), std::string::npos) << line;
  EXPECT_NE(line.find("rotation 0.1250"), std::string::npos) << line;
  EXPECT_NE(line.find("worst residual 3.000e-17"), std::string::npos) << line;
}

}  // namespace
}  // namespace csb::snakeboard
