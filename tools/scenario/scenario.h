// The paper's scenarios (section V) as named, parameterised runs, and the operator commands each one sends.
// Defaults are the paper's values; every parameter can be overridden from the scenario runner's command line.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <csb/board_state_t.hpp>
#include <csb/operator_command_t.hpp>
#include <csb/path_planning/path.h>

namespace csb::scenario {

struct Obstacle {
  double x = 0, y = 0, radius = 0;
};

// What steers the board when no path is given: theta_d = offset (constant), offset + rate (t - start) after start
// (ramp, the paper's circle), offset + A sin(w t) (sine, the paper's sinusoid).
enum class HeadingLaw { kConstant, kRamp, kSine };
// The path the board follows: none (the heading law, with the lateral loop holding x = 0 under a constant law), the
// spec's waypoints with their corners rounded, the paper's two lobes x_d(y) (eq. 25) around the obstacles, or a
// path planned to the goal around the obstacles.
enum class PathKind { kNone, kWaypoints, kPaperLobes, kPlanned };

struct ScenarioSpec {
  std::string name = "spec";    // stand, push, velocity, stop, incline, circle, sinusoid, obstacles, coast
  std::string scene = "scene_flat.xml";  // file name in models/
  double duration_s = 20.0;
  double desired_speed = 0.5;   // m/s, signed along the board's heading
  // Piecewise-constant desired speed: (from time s, speed m/s), times increasing; before the first entry the speed
  // is desired_speed. Empty: desired_speed throughout.
  std::vector<std::pair<double, double>> speed_profile;
  double slope = 0.0;           // rad, ground tilt about world x; positive: uphill along the initial heading (+y)
  double initial_speed = 0.0;   // m/s along the board axis at t = 0
  // The board's start pose (world m, rad): sim_bridge places the board and Cassie there and the estimator starts
  // from it. The scene's own is (0, 0), heading pi/2 (+y).
  double initial_x = 0.0, initial_y = 0.0, initial_heading = 1.5707963267948966;
  double board_mass = -1;       // kg, the simulated board; <= 0: as in the scene (3.3 kg)
  // Rolling resistance Crr of the simulated wheels, a fraction of each wheel's load; always passed to sim_bridge.
  // Default: the scenes' own (models/snakeboard.xml), urethane wheels on a smooth floor.
  double rolling_resistance = 0.005;
  // N: the feet held to the pads by bindings of this strength (models/bindings.xml), the controller told; 0: the
  // paper's friction contact.
  double bindings = 0.0;
  double turn_start_s = 15.0;   // circle: straight run before the turn
  double turn_rate = 0.2;       // circle: theta_d = turn_rate (t - turn_start) + pi/2
  double sine_amplitude = 0.8;  // sinusoid: theta_d = A sin(w t) + pi/2
  double sine_frequency = 1.0;
  double path_amplitude = 0.3;  // obstacles: x_d = +-A sin(y - y_0) around each obstacle
  bool lean = true;
  double friction_coefficient = 0.8;  // mu of the feet on the pads: simulated, assumed by the controller, judged
  std::vector<Obstacle> obstacles;
  double push_start_s = -1, push_duration_s = 0.1, push_force_y = 0;  // stand: lateral impulse on the pelvis
  uint64_t seed = 1;
  bool ride = true;                 // false: stand on the board throughout
  bool drive = true;                // the speed loop's drive gait; false: coast (the sinusoid)
  HeadingLaw heading_law = HeadingLaw::kConstant;
  double heading_offset = 1.5707963267948966;  // rad, theta_d's constant part (pi/2: along world +y)
  PathKind path_kind = PathKind::kNone;
  std::vector<path_planning::Point2> waypoints;  // world m
  bool path_closed = false;
  path_planning::Point2 goal;                    // world m, for a planned path
  std::vector<path_planning::Point2> path;       // the path ridden (waypoints rounded or planned): PreparePath
  double push_force_x = 0, push_force_z = 0;     // N, world, with push_force_y
  bool noise = true;                             // the simulated sensors' noise
  // Off the reference and disturbed (the loops' tests): the line x the lateral loop holds under a constant law
  // along +y (NaN: the line through the start), a torque on the pelvis (N m, world; a yaw push) and a time window
  // of other foot-pad friction in the simulation (a patch of lower friction; the controller is not told).
  double reference_x = std::nan("");
  double torque_push_start_s = -1, torque_push_duration_s = 0.1;
  double torque_push[3] = {0, 0, 0};
  double low_friction_start_s = -1, low_friction_duration_s = 0, low_friction_mu = 0;
};

// Fills spec->path from its waypoints (corners rounded to arcs the board can ride at the spec's speed) or plans it
// to the goal around the obstacles; throws std::invalid_argument saying why no path can be ridden.
void PreparePath(ScenarioSpec* spec);

// The named scenario with the paper's parameters; throws std::invalid_argument for an unknown name.
ScenarioSpec NamedScenario(const std::string& name);
const std::vector<std::string>& ScenarioNames();

// Desired speed at time t (m/s, signed): the profile's entry in force, else desired_speed.
double DesiredSpeed(const ScenarioSpec& s, double t);
// Parses "T1:V1,T2:V2,..." (times increasing, finite); throws std::invalid_argument with the reason.
std::vector<std::pair<double, double>> ParseSpeedProfile(const std::string& text);

// Desired heading at time t (rad, world).
double DesiredHeading(const ScenarioSpec& s, double t, double* rate);
// Desired lateral position (world x) as a function of the board's y (obstacles; 0 otherwise), with its first
// and second derivatives in y.
double DesiredLateral(const ScenarioSpec& s, double y, double* slope, double* second_derivative);

// The operator command for time t given the latest estimated board state.
operator_command_t OperatorCommandAt(const ScenarioSpec& s, double t, const board_state_t& board);

}  // namespace csb::scenario
