// The controller takes the steering geometry from a tools/identify fit; a bad file leaves the config alone.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "csb/controller/controller_config.h"
#include "temp_path.h"

namespace csb::controller {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = csb::test::TempPath(name);
  std::ofstream(path) << text;
  return path;
}

TEST(FittedSnakeboardParameters, TheFittedAxleDistanceBecomesTheSteeringGeometry) {
  ControllerConfig c = LoadControllerConfig(CSB_CONTROLLER_CONFIG);
  const double shipped = c.ride.half_axle_distance;
  const std::string fit =
      WriteFile("fit.yaml", "snakeboard:\n  m: 6.0\n  l: 0.1119\n  J: 0.008\n  Jr: 0.0726\n  Jw: 0.00128\n");
  EXPECT_EQ(ApplyFittedSnakeboardParameters(fit, &c), "");
  EXPECT_DOUBLE_EQ(c.ride.half_axle_distance, 0.1119);
  EXPECT_NE(shipped, 0.1119);
  // A fit without l keeps the configured geometry.
  ControllerConfig d = LoadControllerConfig(CSB_CONTROLLER_CONFIG);
  EXPECT_EQ(ApplyFittedSnakeboardParameters(WriteFile("no_l.yaml", "snakeboard:\n  J: 0.01\n"), &d), "");
  EXPECT_DOUBLE_EQ(d.ride.half_axle_distance, shipped);
}

TEST(FittedSnakeboardParameters, BadFilesAreErrorsNamingTheFileAndLeaveTheConfig) {
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"no_section.yaml", "ride:\n  l: 0.1\n"},
                                   {"negative.yaml", "snakeboard:\n  l: -0.1\n"},
                                   {"implausible.yaml", "snakeboard:\n  l: 3.0\n"},
                                   {"text.yaml", "snakeboard:\n  l: short\n"}}) {
    ControllerConfig c = LoadControllerConfig(CSB_CONTROLLER_CONFIG);
    const double before = c.ride.half_axle_distance;
    const std::string path = WriteFile(name, text);
    const std::string error = ApplyFittedSnakeboardParameters(path, &c);
    EXPECT_NE(error.find(path), std::string::npos) << name << ": " << error;
    EXPECT_DOUBLE_EQ(c.ride.half_axle_distance, before) << name;
  }
  ControllerConfig c = LoadControllerConfig(CSB_CONTROLLER_CONFIG);
  EXPECT_NE(ApplyFittedSnakeboardParameters("/nonexistent/fit.yaml", &c), "");
}

}  // namespace
}  // namespace csb::controller
