// The paper's scenarios (section V) as named, parameterised runs, and the operator commands each one sends.
// Defaults are the paper's values; every parameter can be overridden from the scenario runner's command line.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <csb/board_state_t.hpp>
#include <csb/operator_command_t.hpp>

namespace csb::scenario {

struct Obstacle {
  double x, y, radius;
};

struct ScenarioSpec {
  std::string name;             // stand, push, velocity, stop, incline, circle, sinusoid, obstacles
  std::string scene;            // file name in models/
  double duration_s = 20.0;
  double desired_speed = 0.5;   // m/s, signed along the board's heading
  // Piecewise-constant desired speed: (from time s, speed m/s), times increasing; before the first entry the speed
  // is desired_speed. Empty: desired_speed throughout.
  std::vector<std::pair<double, double>> speed_profile;
  double slope = 0.0;           // rad, ground tilt about world x; positive: uphill along the initial heading (+y)
  double initial_speed = 0.0;   // m/s along the board axis at t = 0
  double board_mass = -1;       // kg, the simulated board; <= 0: as in the scene (3.3 kg)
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
};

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
