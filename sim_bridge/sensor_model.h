// The robot's sensor and actuator imperfections, applied to the simulator's exact signals so that the estimator and
// controller see what the real robot would give them: encoder quantisation, IMU noise and a torque delay.
// Seeded, so that two runs with the same seed are bit-identical.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include <csb/board_sensors_t.hpp>
#include <csb/cassie_joints.h>
#include <csb/robot_output_t.hpp>

namespace csb {

struct SensorNoiseConfig {
  bool enabled = true;
  double motor_encoder_resolution = 0.0;   // rad per count, joint side (0: no quantisation)
  double joint_encoder_resolution = 0.0;   // rad per count
  double joint_encoder_noise = 2e-4;       // rad, one sigma
  double motor_velocity_noise = 0.0;       // rad/s
  double gyro_noise = 5e-4;                // rad/s
  double accel_noise = 1e-2;               // m/s^2
  double orientation_noise = 1e-4;         // rad, small-angle perturbation of the IMU quaternion
  double pad_encoder_resolution = 0.0;     // rad per count
  double wheel_speed_noise = 0.0;          // rad/s
  int torque_delay_steps = 6;              // simulation steps between command and applied torque
};

// Constant errors of one robot's sensors (a model variation's gyro bias and encoder offsets): added to the exact
// readings before the noise and quantisation, and kept when the noise is off (they are the robot's, not noise).
struct SensorBias {
  std::array<double, 3> gyro{};                    // rad/s, IMU frame
  std::array<double, kNumMotors> motor_encoder{};  // rad, joint side, motor order
  std::array<double, kNumEncoders> joint_encoder{};  // rad, robot_output_t.joint_position order
};

// Adds noise and quantisation in place. Draws a fixed number of random numbers per call: deterministic.
class SensorModel {
 public:
  SensorModel(const SensorNoiseConfig& config, uint64_t seed);
  void Corrupt(robot_output_t* out);
  void Corrupt(board_sensors_t* out);
  void SetBias(const SensorBias& bias) { bias_ = bias; }

 private:
  double Gaussian(double sigma);
  SensorNoiseConfig config_;
  SensorBias bias_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Delays motor torques by a fixed number of steps (the robot's ~3 ms), with no allocation.
class TorqueDelayLine {
 public:
  static constexpr int kMaxDelay = 64;
  explicit TorqueDelayLine(int delay_steps);
  // Pushes the newest command and returns the one to apply now.
  const std::array<double, kNumMotors>& Push(const std::array<double, kNumMotors>& torque);

 private:
  int delay_ = 0;
  int head_ = 0;
  std::array<std::array<double, kNumMotors>, kMaxDelay + 1> ring_{};
};

}  // namespace csb
