// Runs the real snakeboard_sim binary: good flags give a CSV with the header, bad flags a message and a
// non-zero exit.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "csv_writer.h"
#include "temp_path.h"

namespace csb::snakeboard {
namespace {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

Result RunSim(const std::string& args) {
  const std::string command = std::string(SNAKEBOARD_SIM_PATH) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

TEST(SnakeboardSimTool, WritesACsvWithTheHeaderAndPrintsASummary) {
  const std::string csv = csb::test::TempPath("parking.csv");
  const Result r = RunSim("--gait parking --duration 6.283185307 --dt 0.002 --csv " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("displacement"), std::string::npos) << r.output;
  const std::size_t rotation = r.output.find("rotation ");
  ASSERT_NE(rotation, std::string::npos) << r.output;
  EXPECT_NEAR(std::stod(r.output.substr(rotation + 9)), 0.0, 1e-3) << r.output;  // parking: no net turn
  std::ifstream in(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header, kCsvHeader);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_NEAR(rows, 629, 2);  // one row every 10 ms plus t = 0
  std::remove(csv.c_str());
}

TEST(SnakeboardSimTool, BadFlagsExitNonZeroWithAMessage) {
  const std::pair<const char*, const char*> cases[] = {
      {"--dt 0", "dt"},
      {"--dt -0.1", "dt"},
      {"--a 0.3,0.3", "expected 3"},
      {"--w nan,1,1", "not a finite number"},
      {"--gait hop", "unknown gait"},
      {"--input force", "--input"},
      {"--Jr -1", "Jr"},
      {"--rolling-resistance -0.01", "rolling_resistance"},
      {"--rolling-damping nan", "rolling_damping"},
      {"--no-such-flag 1", "no-such-flag"},
      {"--a 0,1.5707963267948966,-1.5707963267948966 --phase 0,1.5707963267948966,1.5707963267948966", "singular"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = RunSim(std::string(args) + " --duration 1");
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << " -> " << r.output;
  }
}

// A board held straight, coasting from 1 m/s with Crr 0.01: 1 - 0.0981 * 5 = 0.5095 m/s after 5 s, along +x.
TEST(SnakeboardSimTool, RollingResistanceFlagSlowsACoastingBoard) {
  const std::string csv = csb::test::TempPath("coast.csv");
  const Result r = RunSim("--a 0,0,0 --duration 5 --rolling-resistance 0.01 --initial 0,0,0,1,0,0 --csv " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(csv);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  double t = 0, x = 0, y = 0, theta = 0, psi = 0, phi_b = 0, phi_f = 0, xd = 0;
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &t, &x, &y, &theta, &psi, &phi_b, &phi_f,
                        &xd),
            8)
      << last;
  EXPECT_NEAR(t, 5.0, 1e-9);
  EXPECT_NEAR(xd, 1.0 - 0.01 * 9.81 * 5.0, 1e-6);
  EXPECT_NEAR(x, 5.0 - 0.5 * 0.01 * 9.81 * 25.0, 1e-5);
  std::remove(csv.c_str());
}

TEST(SnakeboardSimTool, ReachingTheSingularConfigurationExitsWithTheTime) {
  // Equal torques on both pads keep them parallel until both reach pi/2.
  const Result r = RunSim("--input torque --a 0.3,0.3,0.3 --duration 10");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("singular configuration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at t = "), std::string::npos) << r.output;
}

TEST(SnakeboardSimTool, PlotWritesAPng) {
  const std::string png = csb::test::TempPath("rotate.png");
  const Result r = RunSim("--gait rotate --duration 6.3 --plot " + png);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::remove(png.c_str());
  std::remove((png + ".csv").c_str());
}

}  // namespace
}  // namespace csb::snakeboard
