// Changes to the loaded scene for sweeps and campaigns: what a deployment does not know about the robot, the board
// and the floor. Applied once, before the standing pose is solved; never during a run.
//
// The scene's part (ApplyModelVariation): the friction between the feet and the pads, the board's mass, its pads'
// distance from its centre, the wheels' rolling resistance, the slope of the ground, every robot body's mass, the
// pelvis' centre of mass, each motor's torque, the joints' damping and dry friction and the leaf springs' stiffness.
// The sensors' and the loop's part (sensor bias, transport delay) is carried here too and applied by sim_bridge's
// loop and robot_emulator (SensorBiasOf, DelayStepsOf). Ranges and their sources: docs/campaigns.md.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include <csb/cassie_joints.h>

namespace csb {

struct ModelVariation {
  double pad_friction = -1;  // sliding friction of the foot-pad contacts; < 0: as in the scene
  double board_mass = -1;    // kg, the board with its pads and wheels; < 0: as in the scene
  // rad: the geom `ground` (a plane through the origin) tilted about world x, so that it rises along +y, the board's
  // initial heading (positive: the board starts uphill). NaN: as in the scene.
  double slope = std::nan("");
  // Rolling resistance Crr of the wheels, a fraction of each wheel's load (wheel_rolling_resistance.h). NaN: as in
  // the scene (0.005).
  double rolling_resistance = std::nan("");
  // N: the feet held to the pads by bindings of this strength (foot_bindings.h); 0: the paper's friction contact.
  // NaN: as in the scene (0).
  double binding_strength = std::nan("");

  // Robot bodies (the pelvis and everything below it) by name: mass and inertia scaled together. Empty: none.
  std::vector<std::pair<std::string, double>> body_mass_scale;
  std::array<double, 3> pelvis_com_offset{{0.0, 0.0, 0.0}};  // m, pelvis frame, added to its centre of mass
  std::array<double, kNumMotors> motor_torque_scale = Ones<kNumMotors>();  // motor order (cassie_joints.h)
  double joint_damping_scale = 1.0;    // every robot joint's and pad pivot's viscous damping
  double joint_friction_scale = 1.0;   // every robot joint's and pad pivot's dry friction (frictionloss)
  double spring_stiffness_scale = 1.0;  // the four leaf springs (shin and heel springs of both legs)
  double pad_offset = 0.0;  // m, added to each pad pivot's distance from the board's centre (l = 0.135 m + this)

  // Applied by the loop, not the scene: the IMU gyro's bias (rad/s, IMU frame), the encoders' offsets (rad, the
  // motor encoders in motor order, the joint encoders in the order of robot_output_t.joint_position), and a
  // transport delay between command and torque that the controller neither configures nor measures (s).
  std::array<double, 3> gyro_bias{{0.0, 0.0, 0.0}};
  std::array<double, kNumMotors> motor_encoder_offset{};
  std::array<double, kNumEncoders> joint_encoder_offset{};
  double transport_delay_s = 0.0;

  template <int N>
  static std::array<double, N> Ones() {
    std::array<double, N> a{};
    a.fill(1.0);
    return a;
  }
};

// Mass of the body `board` and everything below it, kg (0 when the scene has no board).
double BoardMass(const mjModel* m);

// Applies the scene's part of the variation to `m` (and its constants through `d`). False with a reason when a value
// is out of range (friction in (0, 3], board mass in (0, 50] kg, |slope| <= 0.2 rad, rolling resistance in [0, 0.1],
// body mass scales in [0.5, 2], |pelvis CoM offset| <= 0.05 m, torque scales in [0.5, 1.5], damping and friction
// scales in [0.1, 10], spring scale in [0.5, 2], |pad offset| <= 0.02 m) or the scene lacks what it changes (a part
// left at its default asks nothing of the scene: the board alone takes a variation of its own parts).
bool ApplyModelVariation(const ModelVariation& v, mjModel* m, mjData* d, std::string* error);

// Sets the sliding friction of the foot-pad contacts (both sides: MuJoCo takes the larger); false when the scene
// lacks the pads' or the feet's contact geoms. Also used mid-run for a patch of lower friction.
bool SetPadContactFriction(double mu, mjModel* m, std::string* error);

// Checks the loop's part: |gyro bias| <= 0.05 rad/s, |encoder offsets| <= 0.01 rad, delay in [0, 0.01] s.
bool CheckLoopVariation(const ModelVariation& v, std::string* error);

// The transport delay in simulation steps of `timestep_s` (rounded to the nearest).
int DelayStepsOf(const ModelVariation& v, double timestep_s);

// A variation drawn from the campaign ranges (docs/campaigns.md) with its own generator seeded by `seed`: the same
// seed and scene give the same variation on every machine. The robot's bodies are those of `m` below the pelvis.
ModelVariation DrawModelVariation(const mjModel* m, uint64_t seed);

}  // namespace csb
