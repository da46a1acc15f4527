// The scenario spec files: every shipped spec loads (the built-in scenarios' files match them), and a file that
// cannot be run as written is refused naming the file, the line, the key and the reason.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "scenario.h"
#include "scenario_spec_file.h"

namespace csb::scenario {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScenarioSpec(yaml, "test.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ScenarioSpecFile, EveryFieldIsRead) {
  const ScenarioSpec s = ParseScenarioSpec(R"(
name: slalom
duration: 40
initial: {speed: 0.2}
speed: [[0, 0.3], [10, 0.6]]
goal: [1, 10]
obstacles: [[-0.1, 2.5, 0.2], [0.1, 5.5, 0.2]]
lean: false
mu: 0.6
board_mass: 4.0
rolling_resistance: 0.008
bindings: 600
pushes: [[10, 0.1, 5, 100, 0]]
seed: 7
noise: false
)", "test.yaml");
  EXPECT_EQ(s.name, "slalom");
  EXPECT_EQ(s.duration_s, 40);
  EXPECT_EQ(s.initial_speed, 0.2);
  ASSERT_EQ(s.speed_profile.size(), 2u);
  EXPECT_EQ(s.speed_profile[1].first, 10);
  EXPECT_EQ(s.speed_profile[1].second, 0.6);
  EXPECT_EQ(s.desired_speed, 0.3);
  EXPECT_EQ(s.path_kind, PathKind::kPlanned);
  EXPECT_EQ(s.goal.x, 1);
  EXPECT_EQ(s.goal.y, 10);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].y, 5.5);
  EXPECT_FALSE(s.lean);
  EXPECT_EQ(s.friction_coefficient, 0.6);
  EXPECT_EQ(s.board_mass, 4.0);
  EXPECT_EQ(s.rolling_resistance, 0.008);
  EXPECT_EQ(s.bindings, 600);
  EXPECT_EQ(s.push_start_s, 10);
  EXPECT_EQ(s.push_force_x, 5);
  EXPECT_EQ(s.push_force_y, 100);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_FALSE(s.noise);
}

TEST(ScenarioSpecFile, BindingsDefaultToTheFrictionContactAndAreBounded) {
  EXPECT_EQ(ParseScenarioSpec("name: plain\n", "test.yaml").bindings, 0.0);
  EXPECT_NE(ErrorOf("bindings: -5\n").find("bindings"), std::string::npos);
  EXPECT_NE(ErrorOf("bindings: 1e9\n").find("bindings"), std::string::npos);
}

TEST(ScenarioSpecFile, HeadingLawAndWaypoints) {
  const ScenarioSpec h =
      ParseScenarioSpec("heading: {law: sine, amplitude: 0.5, frequency: 2, offset: 1.0}\n", "t.yaml");
  EXPECT_EQ(h.heading_law, HeadingLaw::kSine);
  EXPECT_EQ(h.sine_amplitude, 0.5);
  EXPECT_EQ(h.sine_frequency, 2);
  EXPECT_EQ(h.heading_offset, 1.0);
  const ScenarioSpec p = ParseScenarioSpec("path: [[0, 0], [0, 3], [1, 5]]\n", "t.yaml");
  EXPECT_EQ(p.path_kind, PathKind::kWaypoints);
  ASSERT_EQ(p.waypoints.size(), 3u);
  EXPECT_EQ(p.waypoints[2].x, 1);
  EXPECT_EQ(ParseScenarioSpec("path: paper_lobes\n", "t.yaml").path_kind, PathKind::kPaperLobes);
}

TEST(ScenarioSpecFile, BadFilesNameTheLineTheKeyAndTheReason) {
  EXPECT_EQ(ErrorOf("name: x\nspeeed: 0.5\n").rfind("test.yaml:2: speeed: unknown key", 0), 0u) << ErrorOf("speeed: 1");
  EXPECT_EQ(ErrorOf("speed: fast\n"), "test.yaml:1: speed: expected a number, got 'fast'");
  EXPECT_EQ(ErrorOf("duration: .nan\n"), "test.yaml:1: duration: not a finite number: '.nan'");
  EXPECT_EQ(ErrorOf("duration: -1\n"), "test.yaml:1: duration: -1 is outside [0.01, 3600]");
  EXPECT_EQ(ErrorOf("lean: maybe\n"), "test.yaml:1: lean: expected true or false");
  EXPECT_EQ(ErrorOf("obstacles: [[1, 3, -0.2]]\n"), "test.yaml:1: obstacles[0]: the radius must be in (0, 5] m");
  EXPECT_NE(ErrorOf("obstacles: [[0.1, 0.2, 0.2]]\n").find("overlaps the board's start pose"), std::string::npos);
  EXPECT_EQ(ErrorOf("obstacles: [[1, 3]]\n"), "test.yaml:1: obstacles[0]: expected [x, y, radius] (m)");
  EXPECT_EQ(ErrorOf("path: [[0, 0]]\n"), "test.yaml:1: path: a path needs at least two waypoints");
  EXPECT_NE(ErrorOf("path: [[0, 0], [0, 3]]\ngoal: [0, 5]\n").find("not both"), std::string::npos);
  EXPECT_NE(ErrorOf("path: [[0, 0], [0, 3]]\nheading: {law: sine}\n").find("exclude each other"), std::string::npos);
  EXPECT_NE(ErrorOf("heading: {law: spiral}\n").find("'spiral' is not one of constant | ramp | sine"),
            std::string::npos);
  EXPECT_NE(ErrorOf("initial: {z: 1}\n").find("initial.z: unknown key"), std::string::npos);
  EXPECT_EQ(ErrorOf("initial: {x: .inf}\n"), "test.yaml:1: initial.x: not a finite number: '.inf'");
  EXPECT_NE(ErrorOf("slope: 0.1\n").find("a slope needs scene: incline"), std::string::npos);
  EXPECT_NE(ErrorOf("speed: [[5, 0.3], [2, 0.6]]\n").find("increasing"), std::string::npos);
  EXPECT_NE(ErrorOf("pushes: [[1, 0.1, 0, 1, 0], [2, 0.1, 0, 1, 0]]\n").find("one push per run"), std::string::npos);
  EXPECT_NE(ErrorOf("name: [a\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("empty"), std::string::npos);
  EXPECT_NE(ErrorOf("- 1\n- 2\n").find("expected a mapping"), std::string::npos);
  EXPECT_THROW(LoadScenarioSpecFile("/nonexistent.yaml"), SpecError);
}

// The start pose moves the check of an obstacle on it, and a heading law starts from its heading.
TEST(ScenarioSpecFile, StartPoseIsReadAndObstaclesOnItAreRefused) {
  const ScenarioSpec s = ParseScenarioSpec("initial: {x: 2, y: -1, heading: 0, speed: 0.3}\n", "t.yaml");
  EXPECT_EQ(s.initial_x, 2);
  EXPECT_EQ(s.initial_y, -1);
  EXPECT_EQ(s.initial_heading, 0);
  EXPECT_EQ(s.initial_speed, 0.3);
  EXPECT_EQ(s.heading_offset, 0) << "a constant heading law holds the start heading";
  EXPECT_EQ(ParseScenarioSpec("initial: {heading: 0}\nheading: {offset: 1}\n", "t.yaml").heading_offset, 1);
  EXPECT_EQ(ErrorOf("initial: {x: 2, y: -1}\nobstacles: [[2.1, -0.8, 0.1]]\n"),
            "test.yaml:2: obstacles[0]: the obstacle overlaps the board's start pose at (2, -1) (it must stay 0.27 m "
            "clear of it)");
  EXPECT_NO_THROW(ParseScenarioSpec("initial: {x: 2, y: -1}\nobstacles: [[0.1, 0.2, 0.1]]\n", "t.yaml"))
      << "the scene's origin is no longer the start";
}

TEST(ScenarioSpecFile, CornerTooTightForTheBoardIsRefusedWhenPrepared) {
  ScenarioSpec s = ParseScenarioSpec("speed: 0.4\npath: [[0, 0], [0, 1], [1, 1.2], [1, 3]]\n", "t.yaml");
  try {
    PreparePath(&s);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the board needs >= 1.35 m"), std::string::npos) << e.what();
  }
}

// The built-in scenarios written out as files give the same runs.
TEST(ScenarioSpecFile, ShippedSpecsOfTheBuiltInScenariosMatchThem) {
  for (const std::string& name : ScenarioNames()) {
    SCOPED_TRACE(name);
    const ScenarioSpec file = LoadScenarioSpecFile(std::string(CSB_SPEC_DIR) + "/" + name + ".yaml");
    const ScenarioSpec built = NamedScenario(name);
    EXPECT_EQ(file.name, built.name);
    EXPECT_EQ(file.duration_s, built.duration_s);
    EXPECT_EQ(file.ride, built.ride);
    EXPECT_EQ(file.drive, built.drive);
    EXPECT_EQ(file.initial_speed, built.initial_speed);
    EXPECT_EQ(file.slope, built.slope);
    EXPECT_EQ(file.heading_law, built.heading_law);
    EXPECT_NEAR(file.heading_offset, built.heading_offset, 1e-4);
    EXPECT_EQ(file.path_kind, built.path_kind);
    EXPECT_EQ(file.obstacles.size(), built.obstacles.size());
    EXPECT_EQ(file.push_start_s, built.push_start_s);
    EXPECT_EQ(file.push_force_y, built.push_force_y);
    for (double t : {0.0, 5.0, 14.0, 16.0, 25.0}) {
      EXPECT_EQ(DesiredSpeed(file, t), DesiredSpeed(built, t)) << t;
      double rf = 0, rb = 0;
      EXPECT_NEAR(DesiredHeading(file, t, &rf), DesiredHeading(built, t, &rb), 1e-4) << t;
    }
  }
}

TEST(ScenarioSpecFile, ShippedPathSpecsCanBeRidden) {
  for (const char* name : {"figure_eight", "waypoints_x", "slalom"}) {
    SCOPED_TRACE(name);
    ScenarioSpec s = LoadScenarioSpecFile(std::string(CSB_SPEC_DIR) + "/" + name + ".yaml");
    PreparePath(&s);
    EXPECT_GT(s.path.size(), 10u);
  }
}

// The loops' specs: off the reference line, a yaw torque, a patch of lower friction; bad values refused by key.
TEST(ScenarioSpecFile, DisturbancesAndReferenceLineAreRead) {
  const ScenarioSpec s = ParseScenarioSpec(R"(
reference_x: -0.25
torque_pushes: [[6, 0.25, 0, 0, 20]]
low_friction: [5, 4, 0.27]
)", "test.yaml");
  EXPECT_EQ(s.reference_x, -0.25);
  EXPECT_EQ(s.torque_push_start_s, 6.0);
  EXPECT_EQ(s.torque_push_duration_s, 0.25);
  EXPECT_EQ(s.torque_push[2], 20.0);
  EXPECT_EQ(s.low_friction_start_s, 5.0);
  EXPECT_EQ(s.low_friction_duration_s, 4.0);
  EXPECT_EQ(s.low_friction_mu, 0.27);
  EXPECT_TRUE(std::isnan(ParseScenarioSpec("speed: 0.3\n", "test.yaml").reference_x));
  EXPECT_NE(ErrorOf("torque_pushes: [[6, 0.25, 0, 0, 5000]]\n").find("beyond 1000 N m"), std::string::npos);
  EXPECT_NE(ErrorOf("torque_pushes: [[6, 0, 0, 0, 5]]\n").find("duration"), std::string::npos);
  EXPECT_NE(ErrorOf("low_friction: [5, 4]\n").find("expected [start s, duration s, mu]"), std::string::npos);
  EXPECT_NE(ErrorOf("low_friction: [5, 4, 9]\n").find("low_friction"), std::string::npos);
  EXPECT_NE(ErrorOf("reference_x: far\n").find("reference_x"), std::string::npos);
}

TEST(ScenarioSpecFile, ShippedLoopSpecsLoad) {
  for (const char* name : {"off_reference", "off_speed", "shove_on_path", "yaw_push", "low_friction_patch"}) {
    SCOPED_TRACE(name);
    ScenarioSpec s = LoadScenarioSpecFile(std::string(CSB_SPEC_DIR) + "/loops/" + name + ".yaml");
    PreparePath(&s);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.desired_speed, 0.3);
  }
}

}  // namespace
}  // namespace csb::scenario
