// Typed configuration of the controller process, read from YAML (controller/config/controller.yaml documents the
// values in use). Every field is required; derived values are computed after parsing.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include <csb/cassie_joints.h>

#include "csb/controller/ride_settings.h"

namespace csb::controller {

struct BalanceGains {
  Eigen::Vector3d kp_com = Eigen::Vector3d::Zero();     // N/m, CoM position error (x, y, z world)
  Eigen::Vector3d kd_com = Eigen::Vector3d::Zero();     // N s/m
  Eigen::Vector3d kr = Eigen::Vector3d::Zero();         // N m/rad, pelvis orientation error (pelvis frame)
  Eigen::Vector3d dr = Eigen::Vector3d::Zero();         // N m s/rad
  double kp_hip_yaw = 0;      // N m/rad, eq. 16
  double kd_hip_yaw = 0;      // N m s/rad
  std::array<double, kMotorsPerLeg> joint_damping{};  // N m s/rad per motor of a leg, added to the QP torques
};

struct BalanceWeights {
  std::array<double, 6> wrench{};  // force rows (1/N^2), torque rows (1/(N m)^2)
  double hip_yaw_torque = 0;
  double quasi_static = 0;
  double force_norm = 0;
  double edge_regularisation = 0;
  double torque_regularisation = 0;
};

struct BalanceTarget {
  double com_height = 0;          // m, CoM above the mean of the four contact points
  // M, CoM offset from the feet centre in the board frame (x along the board).
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();
};

struct ContactSettings {
  double friction_coefficient = 0;  // mu used by the QP (kept below the true pad friction)
  double friction_margin = 0;     // share of a surface's true mu the QP assumes: the scenario runner's scaling
  double normal_force_min = 0;    // N, keeps every point loaded
  double normal_force_max = 0;    // N
};

struct SafetySettings {
  double stale_state_ms = 0;      // no state for this long: damping
  double max_tilt_rad = 0;        // pelvis tilt from vertical beyond this: damping (latched)
  double damping_gain = 0;        // N m s/rad, motor damping in damping mode
};

// The longest prediction horizon, actuation and transport delay together: a prediction that far is no help to a
// balance loop. A measured transport delay is clamped to it.
inline constexpr double kMaxPredictionHorizonMs = 50.0;

// The delay between a sample and the torque it leads to at the joints, over which the controller predicts the
// state before it solves (StatePredictor).
struct DelayCompensationSettings {
  bool enabled = false;           // off: the controller solves for the measured state
  double actuation_delay_ms = 0;  // command to torque at the joints (the drives)
  // Sample to command. Measured (transport_delay: measured): the bridge's figure carried on each robot state (the
  // age of the state behind the acting command, docs/realtime.md), with transport_delay_ms the value until one is
  // measured and whenever none is; configured: transport_delay_ms always.
  bool transport_delay_measured = false;
  double transport_delay_ms = 0;
  // The sample-to-torque delay at which the pelvis rate gain balance.dr was tuned. A longer horizon scales dr by
  // this over the horizon (WithDelayScaledGains): the rate loop's phase lag at its crossover, crossover times delay,
  // stays what it was tuned at, where the prediction of positions alone leaves it to oscillate.
  double rate_gain_tuned_delay_ms = 0;
};

// The limits that change when bindings hold the feet to the pads (sim_bridge --bindings, controller --bindings):
// the binding carries the shear and pull that the friction contact could not, so the QP may ask more tangential
// force per normal load and the gait may swing harder and faster.
struct BindingSettings {
  double friction_coefficient = 0;  // the QP's mu (contact.friction_coefficient) with the binding's shear
  double swing_acceleration_max = 0;  // m/s^2, the swinging pad's sideways acceleration (ride.swing_budget's product)
  double rotor_acceleration_max = 0;  // rad/s^2, ride.rotor_acceleration_max
  double pad_amplitude_max = 0;   // rad, ride.pad_amplitude_max
  double brake_pad_amplitude_max = 0;  // rad, ride.brake_pad_amplitude_max
  double frequency = 0;           // rad/s, ride.frequency: the gait's w at rest
  double frequency_max = 0;       // rad/s, ride.frequency_max: the gait's w at speed
  double brake_frequency_max = 0;  // rad/s, ride.brake_frequency_max: w at speed while braking
};

struct QpSettings {
  int max_iterations = 0;
};

struct ControllerConfig {
  BalanceGains gains;
  BalanceWeights weights;
  BalanceTarget target;
  ContactSettings contact;
  SafetySettings safety;
  QpSettings qp;
  DelayCompensationSettings delay_compensation;
  RideSettings ride;
  BindingSettings bindings;  // used only with UseBindings
  std::array<double, kNumMotors> torque_limit{};  // N m, joint side, motor order (<= the drives' limits)
  std::string urdf_path;                        // reduced model; relative paths resolve against the config file
};

// Throws std::runtime_error naming the file and the field.
ControllerConfig LoadControllerConfig(const std::string& path);

// The configuration for feet held to the pads by bindings: the bindings section's values in place of the friction
// contact's.
void UseBindings(ControllerConfig* c);

// The simplified model's parameters fitted to the board's real motion (tools/identify writes them as a
// "snakeboard:" section): of these the controller uses l, the steering geometry of the turn feedforward and the
// lean (ride.half_axle_distance). Returns an error sentence naming the file, empty on success (then *c updated).
std::string ApplyFittedSnakeboardParameters(const std::string& path, ControllerConfig* c);

}  // namespace csb::controller
