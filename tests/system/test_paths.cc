// Paths in any direction, ridden by the whole stack: each case runs the real `scenario` runner with a spec file
// (sim_bridge lockstep with sensor noise, the real estimator, the controller) and checks its metrics.json. Every
// case runs in its own private network namespace (see CMakeLists.txt).
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb {
namespace {

struct SpecRun {
  int rc = -1;
  std::string log;
  YAML::Node metrics;
};

SpecRun RunSpec(const std::string& spec, const std::string& tag) {
  const std::string out = csb::test::TempPath("paths_" + tag);
  process::ChildProcess runner({CSB_SCENARIO, "--spec", spec, "--out", out, "--no-plots", "--no-log", "--quiet"},
                               out + ".log");
  SpecRun r;
  r.rc = runner.Wait(900);
  r.log = process::ReadFile(out + ".log");
  if (r.rc == 0) r.metrics = YAML::LoadFile(out + "/metrics.json");
  else r.log += process::ReadFile(out + "/sim_bridge.log") + process::ReadFile(out + "/controller.log");
  return r;
}

std::string WriteSpec(const std::string& tag, const std::string& text) {
  const std::string path = csb::test::TempPath("paths_" + tag + ".yaml");
  std::ofstream(path) << text;
  return path;
}

void ExpectFollowedToTheEnd(const YAML::Node& m, double cross_track_rms) {
  EXPECT_FALSE(m["fell"].as<bool>());
  EXPECT_LT(m["path_cross_track_rms"].as<double>(), cross_track_rms);
  EXPECT_TRUE(m["goal_reached"].as<bool>()) << "closest to the end: " << m["goal_distance_min"].as<double>() << " m";
}

// Two circles of 3 m diameter at 0.4 m/s, through their crossing twice, ending where they began.
TEST(Paths, FigureEightOfTwo3mCircles) {
  const SpecRun r = RunSpec(std::string(CSB_SPEC_DIR) + "/figure_eight.yaml", "figure_eight");
  ASSERT_EQ(r.rc, 0) << r.log;
  ExpectFollowedToTheEnd(r.metrics, 0.15);
  std::printf("figure-eight: cross-track RMS %.3f m, worst %.3f m, end reached at %.1f s\n",
              r.metrics["path_cross_track_rms"].as<double>(), r.metrics["path_cross_track_max"].as<double>(),
              r.metrics["goal_time_s"].as<double>());
}

// Waypoints that turn the board off its start heading (+y) onto world +x and ride 3 m along it to the end.
TEST(Paths, WaypointPathAlongWorldX) {
  const SpecRun r = RunSpec(std::string(CSB_SPEC_DIR) + "/waypoints_x.yaml", "waypoints_x");
  ASSERT_EQ(r.rc, 0) << r.log;
  // The first corner (45 degrees, radius 1.7 m) begins 0.3 m after the start, before the steering has settled:
  // 0.063 m RMS measured (0.100 m worst; 0.16 m while the board's estimated heading drifted in turns).
  ExpectFollowedToTheEnd(r.metrics, 0.2);
  EXPECT_LT(r.metrics["path_cross_track_max"].as<double>(), 0.3);
  std::printf("waypoints along +x: cross-track RMS %.3f m, worst %.3f m, end (5, 2) reached at %.1f s\n",
              r.metrics["path_cross_track_rms"].as<double>(), r.metrics["path_cross_track_max"].as<double>(),
              r.metrics["goal_time_s"].as<double>());
}

// A start away from the scene's origin, heading south-east (not +y): sim_bridge places the board and Cassie there,
// the estimator starts from the same pose, and a 3 m straight path from it is ridden to its end.
TEST(Paths, StartPoseAwayFromTheOriginAlongAnotherHeading) {
  const std::string spec = WriteSpec("start_pose",
                                     "name: start_pose\nduration: 13\n"
                                     "initial: {x: 1, y: -2, heading: -0.7854, speed: 0.4}\n"
                                     "speed: 0.4\npath: [[1, -2], [3.1213, -4.1213]]\n");
  const SpecRun r = RunSpec(spec, "start_pose");
  ASSERT_EQ(r.rc, 0) << r.log;
  ExpectFollowedToTheEnd(r.metrics, 0.15);
  std::printf("start at (1, -2) heading -pi/4: cross-track RMS %.3f m, worst %.3f m, end reached at %.1f s\n",
              r.metrics["path_cross_track_rms"].as<double>(), r.metrics["path_cross_track_max"].as<double>(),
              r.metrics["goal_time_s"].as<double>());
}

// 4 to 6 spheres of 0.15 to 0.25 m strewn between the start and a goal 6 m ahead, planned around and ridden.
std::string RandomField(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(4, 6);
  std::uniform_real_distribution<double> x(-0.8, 0.8), y(1.2, 5.0), r(0.15, 0.25);
  std::ostringstream spec;
  spec << "name: field_" << seed << "\nduration: 24\ninitial: {speed: 0.4}\nspeed: 0.4\ngoal: [0, 6]\nseed: " << seed
       << "\nobstacles: [";
  const int n = count(rng);
  for (int k = 0; k < n; ++k) spec << (k ? ", " : "") << "[" << x(rng) << ", " << y(rng) << ", " << r(rng) << "]";
  spec << "]\n";
  return spec.str();
}

class RandomObstacleField : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomObstacleField, PassedWithClearanceToTheGoal) {
  const std::string text = RandomField(GetParam());
  const std::string tag = "field_" + std::to_string(GetParam());  // one report directory per seed
  const SpecRun r = RunSpec(WriteSpec(tag, text), tag);
  ASSERT_EQ(r.rc, 0) << text << r.log;
  const YAML::Node& m = r.metrics;
  EXPECT_FALSE(m["fell"].as<bool>());
  ASSERT_GE(m["min_obstacle_clearance"].size(), 4u);
  for (const auto& c : m["min_obstacle_clearance"]) EXPECT_GT(c.as<double>(), 0.0) << text;
  EXPECT_TRUE(m["goal_reached"].as<bool>()) << text << "closest: " << m["goal_distance_min"].as<double>() << " m";
  double worst = 1e9;
  for (const auto& c : m["min_obstacle_clearance"]) worst = std::min(worst, c.as<double>());
  std::printf("field %u: %zu obstacles, least clearance %.3f m, goal reached at %.1f s\n", GetParam(),
              m["min_obstacle_clearance"].size(), worst, m["goal_time_s"].as<double>());
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomObstacleField, ::testing::Values(1u, 2u, 3u));

// A goal walled in by a ring of spheres: refused before any process starts, saying why.
TEST(Paths, InfeasibleSpecIsRefusedWithTheReason) {
  std::ostringstream spec;
  spec << "name: walled_in\ngoal: [0, 6]\nobstacles: [";
  for (int k = 0; k < 40; ++k)
    spec << (k ? ", " : "") << "[" << 1.5 * std::cos(2 * M_PI * k / 40) << ", " << 6 + 1.5 * std::sin(2 * M_PI * k / 40)
         << ", 0.15]";
  spec << "]\n";
  const SpecRun r = RunSpec(WriteSpec("walled_in", spec.str()), "walled_in");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.log.find("no feasible path"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("keeps 0.21 m"), std::string::npos) << r.log;
}

TEST(Paths, BadSpecFileIsRefusedWithFileKeyAndReason) {
  const SpecRun missing = RunSpec("/nonexistent/spec.yaml", "missing");
  EXPECT_EQ(missing.rc, 2);
  EXPECT_NE(missing.log.find("/nonexistent/spec.yaml: cannot read"), std::string::npos) << missing.log;
  const std::string bad = WriteSpec("bad", "name: bad\nspeed: fast\n");
  const SpecRun r = RunSpec(bad, "bad");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.log.find(bad + ":2: speed: expected a number"), std::string::npos) << r.log;
}

}  // namespace
}  // namespace csb
