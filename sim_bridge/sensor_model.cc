#include "sensor_model.h"

#include <algorithm>
#include <cmath>

namespace csb {
namespace {

double Quantise(double value, double resolution) {
  return resolution > 0 ? std::round(value / resolution) * resolution : value;
}

}  // namespace

SensorModel::SensorModel(const SensorNoiseConfig& config, uint64_t seed) : config_(config), rng_(seed) {}

double SensorModel::Gaussian(double sigma) {
  const double n = normal_(rng_);  // always drawn, so the stream does not depend on which sigmas are zero
  return sigma * n;
}

void SensorModel::Corrupt(robot_output_t* out) {
  for (int i = 0; i < kNumMotors; ++i) out->motor_position[i] += bias_.motor_encoder[i];
  for (int i = 0; i < kNumEncoders; ++i) out->joint_position[i] += bias_.joint_encoder[i];
  for (int i = 0; i < 3; ++i) out->imu_angular_velocity[i] += bias_.gyro[i];
  if (!config_.enabled) return;
  for (int i = 0; i < kNumMotors; ++i) {
    out->motor_position[i] = Quantise(out->motor_position[i], config_.motor_encoder_resolution);
    out->motor_velocity[i] += Gaussian(config_.motor_velocity_noise);
  }
  for (int i = 0; i < kNumEncoders; ++i) {
    out->joint_position[i] =
        Quantise(out->joint_position[i] + Gaussian(config_.joint_encoder_noise), config_.joint_encoder_resolution);
  }
  for (int i = 0; i < 3; ++i) {
    out->imu_angular_velocity[i] += Gaussian(config_.gyro_noise);
    out->imu_linear_acceleration[i] += Gaussian(config_.accel_noise);
  }
  // Small rotation exp(d/2) applied on the right of the true orientation.
  const double dx = Gaussian(config_.orientation_noise), dy = Gaussian(config_.orientation_noise),
               dz = Gaussian(config_.orientation_noise);
  double* q = out->imu_orientation;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double bw = 1.0, bx = 0.5 * dx, by = 0.5 * dy, bz = 0.5 * dz;
  double r[4] = {w * bw - x * bx - y * by - z * bz, w * bx + x * bw + y * bz - z * by,
                 w * by - x * bz + y * bw + z * bx, w * bz + x * by - y * bx + z * bw};
  const double norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  for (int i = 0; i < 4; ++i) q[i] = r[i] / norm;
}

void SensorModel::Corrupt(board_sensors_t* out) {
  if (!config_.enabled) return;
  out->pad_angle_back = Quantise(out->pad_angle_back, config_.pad_encoder_resolution);
  out->pad_angle_front = Quantise(out->pad_angle_front, config_.pad_encoder_resolution);
  for (double& w : out->wheel_speed) w += Gaussian(config_.wheel_speed_noise);
  for (int i = 0; i < 3; ++i) {
    out->gyro[i] += Gaussian(config_.gyro_noise);
    out->accel[i] += Gaussian(config_.accel_noise);
  }
}

TorqueDelayLine::TorqueDelayLine(int delay_steps) : delay_(std::clamp(delay_steps, 0, kMaxDelay)) {}

const std::array<double, kNumMotors>& TorqueDelayLine::Push(const std::array<double, kNumMotors>& torque) {
  ring_[head_] = torque;
  const int size = kMaxDelay + 1;
  const int out = (head_ - delay_ + size) % size;
  head_ = (head_ + 1) % size;
  return ring_[out];
}

}  // namespace csb
