// Cassie on the snakeboard in MuJoCo: loads a scene, finds every joint, actuator and sensor the stack needs by name,
// steps at the model's timestep and reads out what the robot, the board node and the ground truth report.
// Configuration errors (missing file, missing name) are reported by Load before anything runs.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include <csb/board_sensors_t.hpp>
#include <csb/cassie_joints.h>
#include <csb/ground_truth_t.hpp>
#include <csb/mujoco/mujoco_handles.h>
#include <csb/robot_output_t.hpp>

#include "csb/cassie_board_sim/model_variation.h"
#include "csb/cassie_board_sim/foot_bindings.h"
#include "csb/cassie_board_sim/wheel_rolling_resistance.h"

namespace csb {

// Indices into the MuJoCo model, resolved once at load.
struct SimIndex {
  int pelvis_body = -1, pelvis_qpos = -1, pelvis_dof = -1;
  int board_body = -1, board_qpos = -1, board_dof = -1;
  std::array<int, kNumMotors> actuator{};
  std::array<int, kNumMotors> motor_qpos{}, motor_dof{};
  std::array<int, kNumLegJoints> joint_qpos{}, joint_dof{};
  std::array<int, kNumSprings> spring_qpos{}, spring_dof{};
  std::array<int, kNumContactPoints> contact_site{}, contact_body{};
  int pad_back_qpos = -1, pad_front_qpos = -1, pad_back_dof = -1, pad_front_dof = -1;
  std::array<int, 4> wheel_dof{};
  int imu_gyro_adr = -1, imu_accel_adr = -1, imu_site = -1;
  int board_gyro_adr = -1, board_accel_adr = -1, board_site = -1;
};

class CassieBoardSim {
 public:
  // Loads the scene; returns nullptr and fills `error` on any problem.
  static std::unique_ptr<CassieBoardSim> Load(const std::string& scene_path, std::string* error);

  // Puts Cassie standing on the pads (keyframe `stand`, refined by the initial-pose solver). Returns false and
  // fills `error` when the pose cannot be solved.
  bool ResetToStandingPose(std::string* error);

  // Sweeps: pad friction, board mass, rolling resistance and slope (model_variation.h). Call before ResetToStandingPose.
  bool ApplyVariation(const ModelVariation& v, std::string* error) {
    if (!ApplyModelVariation(v, model_.get(), data_.get(), error)) return false;
    if (!std::isnan(v.slope)) slope_ = v.slope;
    return true;
  }

  // Where the board starts: its centre at (x, y) and its heading (rad, world), Cassie turned and moved with it
  // about the board's centre. Call before ResetToStandingPose. Without it the scene's: (0, 0), heading pi/2.
  void SetStartPose(double x, double y, double heading) {
    start_x_ = x, start_y_ = y, start_heading_ = heading;
    has_start_pose_ = true;
  }

  // Gives the robot and the board a common velocity along the board axis (the paper's initial speeds), with the
  // wheels rolling. Call after ResetToStandingPose.
  void SetInitialSpeed(double speed);

  // Sets the joint-side torques for the next step, clamped to the model's actuator limits. NaN zeroes all.
  void SetMotorTorques(const std::array<double, kNumMotors>& torque);
  // A force on the pelvis (world frame, N) applied until changed.
  void SetPelvisForce(double fx, double fy, double fz);
  // A torque on the pelvis (world frame, N m) applied until changed (a yaw push: tz).
  void SetPelvisTorque(double tx, double ty, double tz);
  // The foot-pad contacts' friction changed mid-run (a patch of lower friction); false when the scene lacks them.
  bool SetPadFriction(double mu, std::string* error) { return SetPadContactFriction(mu, model_.get(), error); }
  void Step();

  double time() const { return data_->time; }
  int64_t step_count() const { return step_count_; }
  int64_t warning_count() const;

  // Exact (noise-free) readings; the sensor model corrupts copies of them.
  void ReadRobotOutput(robot_output_t* out) const;
  void ReadBoardSensors(board_sensors_t* out) const;
  void ReadGroundTruth(ground_truth_t* out) const;

  const mjModel* model() const { return model_.get(); }
  // Each wheel's rolling resistance at the ground, N, as set after the last solve (back left, back right, front
  // left, front right).
  std::array<double, WheelRollingResistance::kNumWheels> RollingResistanceForces() const {
    return rolling_.ResistingForces(model_.get());
  }
  mjData* data() { return data_.get(); }
  // The feet's bindings (engaged by ResetToStandingPose when the scene has a strength above 0).
  const FootBindings& bindings() const { return bindings_; }

 private:
  CassieBoardSim(MjModelPtr model, MjDataPtr data, const SimIndex& index, const WheelRollingResistance& rolling,
                 const FootBindings& bindings);
  double PelvisYaw() const;
  double BoardYaw() const;
  void PlaceStanceAtStartPose();
  void TiltStanceOntoSlope();

  MjModelPtr model_;
  MjDataPtr data_;
  SimIndex index_;
  WheelRollingResistance rolling_;  // the wheels' dry friction, set from their loads after every solve
  FootBindings bindings_;           // the feet held to the pads, when the scene's binding_strength is above 0
  int64_t step_count_ = 0;
  double slope_ = 0.0;       // rad, the ground's tilt about world x (ApplyVariation): the stance is tilted with it
  bool has_start_pose_ = false;
  double start_x_ = 0.0, start_y_ = 0.0, start_heading_ = 0.0;  // SetStartPose
  double psi_offset_ = 0.0;  // pelvis yaw minus board yaw in the nominal stance: psi is measured from it
  // Foot contact forces of the last constraint solve, captured inside Step() while contacts and forces agree.
  std::array<double, 3 * kNumContactPoints> foot_force_{};
  std::array<bool, kNumContactPoints> foot_in_contact_{};
  void CaptureFootForces();
};

}  // namespace csb
