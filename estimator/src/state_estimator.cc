#include "csb/estimator/state_estimator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "csb/estimator/contact_detector.h"
#include "csb/estimator/input_check.h"
#include "csb/estimator/so3.h"

namespace csb::estimator {
namespace {

// Longest IMU step integrated at once; a longer gap is an outage the filter coasts over.
constexpr double kMaxImuStep = 0.01;

Eigen::Matrix3d ImuOrientation(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
}

Eigen::Matrix3d RollPitchWithYaw(const Eigen::Vector4d& wxyz, double yaw) {
  const Eigen::Matrix3d imu = ImuOrientation(wxyz);
  return Eigen::AngleAxisd(yaw - YawOf(imu), Eigen::Vector3d::UnitZ()).toRotationMatrix() * imu;
}

}  // namespace

bool IsFinite(const RobotState& r) {
  return r.pelvis_position.allFinite() && r.pelvis_orientation.coeffs().allFinite() &&
         r.pelvis_velocity.allFinite() && r.pelvis_angular_velocity.allFinite() && r.joint_position.allFinite() &&
         r.joint_velocity.allFinite() && r.spring_deflection.allFinite() && r.pelvis_position_std.allFinite() &&
         r.pelvis_velocity_std.allFinite();
}

bool IsFinite(const BoardState& b) {
  const double values[] = {b.x,  b.y,    b.theta,  b.psi,  b.phi_b,  b.phi_f, b.xd, b.yd,
                           b.thetad, b.psid, b.phi_bd, b.phi_fd, b.speed, b.distance_travelled, b.position_std};
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

StateEstimator::StateEstimator(const EstimatorConfig& config, const LegKinematics& kinematics)
    : config_(config),
      kinematics_(kinematics),
      board_(config.board, config.board_noise),
      pelvis_(config.pelvis_noise, config.imu_position_in_pelvis) {
  board_.Reset(config.initial_board_pose);
  for (int i = 0; i < kNumContactPoints; ++i) {
    contact_kinematics_.position[i].setZero();
    contact_kinematics_.jacobian[i].setZero();
  }
}

void StateEstimator::OnBoardSample(const BoardSample& sample) {
  if (!IsUsable(sample)) {
    ++counters_.malformed_board_samples;
    return;
  }
  if (!board_.Update(sample)) {
    ++counters_.reordered_board_samples;
    return;
  }
  ++counters_.board_samples;
}

void StateEstimator::OnRobotSample(const RobotSample& sample, RobotState* robot, BoardState* board) {
  const bool usable = IsUsable(sample);
  const bool in_order = !pelvis_.initialised() || sample.utime > last_robot_utime_;
  if (!usable) ++counters_.malformed_robot_samples;
  if (usable && !in_order) ++counters_.reordered_robot_samples;
  if (usable && in_order) {
    ++counters_.robot_samples;
    kinematics_.MapJoints(sample, &joints_);
    kinematics_.Evaluate(joints_.position, &contact_kinematics_);
    contact_ = DetectContacts(joints_.spring_deflection, config_.contact_deflection_threshold);
    if (!pelvis_.initialised()) {
      InitialisePelvis(sample);
    } else {
      const double dt = std::min(1e-6 * static_cast<double>(sample.utime - last_robot_utime_), kMaxImuStep);
      pelvis_.Propagate(dt, sample.gyro, sample.accel);
      pelvis_.FuseImuTilt(ImuOrientation(sample.imu_orientation_wxyz));
      // The board estimate is fresh enough to measure against when it is no older than the stale timeout.
      const bool board_fresh = board_.initialised() &&
                               1e-6 * static_cast<double>(sample.utime - board_.utime()) <= config_.stale_timeout;
      if (board_fresh) {
        counters_.rejected_measurements +=
            pelvis_.FuseContacts(contact_kinematics_, joints_.velocity, contact_, CurrentPadMotion());
      } else {
        ++counters_.kinematic_updates_skipped;
      }
    }
    if (!pelvis_.Healthy(config_.max_velocity_std)) {
      ++counters_.filter_resets;
      InitialisePelvis(sample);
    }
    last_robot_utime_ = sample.utime;
    PublishableEstimate(sample);
  }
  *robot = last_robot_;
  *board = last_board_;
  robot->utime = board->utime = sample.utime;
  robot->sample_seq = board->sample_seq = sample.seq;
  robot->transport_delay_measured = sample.transport_delay_measured;
  robot->transport_delay_us = sample.transport_delay_us;
}

// Takes the filters' estimate as the output when every number of it is finite. Otherwise (never seen with sane
// inputs: a guard against inputs no check anticipated) both filters start again, the board from the last output
// pose, and the last finite output is held if the restarted filters do not give a finite one either.
void StateEstimator::PublishableEstimate(const RobotSample& sample) {
  FillRobotState(&candidate_robot_);
  FillBoardState(&candidate_board_);
  if (!IsFinite(candidate_robot_) || !IsFinite(candidate_board_)) {
    ++counters_.non_finite_outputs;
    const Eigen::Vector3d pose = have_output_ ? Eigen::Vector3d(last_board_.x, last_board_.y, last_board_.theta)
                                              : config_.initial_board_pose;
    board_.Reset(pose);
    InitialisePelvis(sample);
    FillRobotState(&candidate_robot_);
    FillBoardState(&candidate_board_);
    if (!IsFinite(candidate_robot_) || !IsFinite(candidate_board_)) return;
  }
  last_robot_ = candidate_robot_;
  last_board_ = candidate_board_;
  have_output_ = true;
}

bool StateEstimator::Healthy() const { return !pelvis_.initialised() || pelvis_.Healthy(config_.max_velocity_std); }

// Roll and pitch from the IMU's own orientation; yaw from the board heading and the nominal stance (the IMU yaw
// is arbitrary on the robot). The feet are placed at the board centre, at the contact-point height.
void StateEstimator::InitialisePelvis(const RobotSample& sample) {
  const Eigen::Matrix3d r = RollPitchWithYaw(sample.imu_orientation_wxyz, board_.theta() + config_.pelvis_yaw_offset);
  Eigen::Vector3d feet = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : contact_kinematics_.position) feet += p / kNumContactPoints;
  const Eigen::Vector3d board_centre(board_.x(), board_.y(), config_.board.contact_point_height);
  pelvis_.Initialise(r, board_centre - r * feet);
}

PadMotion StateEstimator::CurrentPadMotion() const {
  PadMotion m;
  m.board_heading = board_.theta();
  for (Pad pad : {kBackPad, kFrontPad}) {
    m.hinge_position[pad] << board_.HingePosition(pad), config_.board.contact_point_height;
    m.hinge_velocity[pad] << board_.HingeVelocity(pad), 0.0;
    m.yaw_rate[pad] = board_.PadYawRate(pad);
    m.pad_heading[pad] = board_.theta() + board_.pad_angle(pad);
  }
  return m;
}

void StateEstimator::FillRobotState(RobotState* out) const {
  out->pelvis_position = pelvis_.pelvis_position();
  out->pelvis_orientation = Eigen::Quaterniond(pelvis_.orientation()).normalized();
  out->pelvis_velocity = pelvis_.pelvis_velocity();
  out->pelvis_angular_velocity = pelvis_.angular_velocity();
  out->joint_position = joints_.position;
  out->joint_velocity = joints_.velocity;
  out->spring_deflection = joints_.spring_deflection;
  out->foot_contact = contact_;
  out->pelvis_position_std = pelvis_.position_std();
  out->pelvis_velocity_std = pelvis_.velocity_std();
}

// psi is the pelvis yaw relative to the board minus its nominal-stance value; its rate is the pelvis yaw rate
// in the world less the board's.
void StateEstimator::FillBoardState(BoardState* out) const {
  board_.Fill(out);
  const Eigen::Matrix3d r = pelvis_.orientation();
  out->psi = WrapAngle(YawOf(r) - board_.theta() - config_.pelvis_yaw_offset);
  out->psid = (r * pelvis_.angular_velocity()).z() - board_.yaw_rate();
}

}  // namespace csb::estimator
