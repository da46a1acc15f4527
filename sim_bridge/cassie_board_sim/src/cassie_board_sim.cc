#include "csb/cassie_board_sim/cassie_board_sim.h"

#include <cmath>
#include <string_view>

#include <csb/geometry.h>

#include "csb/cassie_board_sim/initial_pose.h"

namespace csb {
namespace {

int Id(const mjModel* m, mjtObj type, std::string_view name, std::string* missing) {
  const int id = mj_name2id(m, type, std::string(name).c_str());
  if (id < 0 && missing->empty()) *missing = std::string(name);
  return id;
}

// Address in sensordata of the first sensor of `type` attached to site `site`, or -1.
int SiteSensorAdr(const mjModel* m, mjtSensor type, int site) {
  for (int i = 0; i < m->nsensor; ++i)
    if (m->sensor_type[i] == type && m->sensor_objtype[i] == mjOBJ_SITE && m->sensor_objid[i] == site)
      return m->sensor_adr[i];
  return -1;
}

double YawOfXAxis(const mjtNum* xmat) { return std::atan2(xmat[3], xmat[0]); }

bool ResolveIndex(const mjModel* m, SimIndex* ix, std::string* error) {
  std::string missing;
  ix->pelvis_body = Id(m, mjOBJ_BODY, "pelvis", &missing);
  ix->board_body = Id(m, mjOBJ_BODY, "board", &missing);
  for (int i = 0; i < kNumMotors; ++i) ix->actuator[i] = Id(m, mjOBJ_ACTUATOR, kMotorNames[i], &missing);
  std::array<int, kNumLegJoints> joint{};
  for (int i = 0; i < kNumLegJoints; ++i) joint[i] = Id(m, mjOBJ_JOINT, kJointNames[i], &missing);
  const std::array<std::string_view, kNumSprings> springs = {"left_shin", "left_heel_spring", "right_shin",
                                                            "right_heel_spring"};
  std::array<int, kNumSprings> spring{};
  for (int i = 0; i < kNumSprings; ++i) spring[i] = Id(m, mjOBJ_JOINT, springs[i], &missing);
  for (int i = 0; i < kNumContactPoints; ++i) ix->contact_site[i] = Id(m, mjOBJ_SITE, kContactPointNames[i], &missing);
  const int pad_back = Id(m, mjOBJ_JOINT, "pad_back", &missing);
  const int pad_front = Id(m, mjOBJ_JOINT, "pad_front", &missing);
  const std::array<std::string_view, 4> wheels = {"wheel_back_left", "wheel_back_right", "wheel_front_left",
                                                  "wheel_front_right"};
  std::array<int, 4> wheel{};
  for (int i = 0; i < 4; ++i) wheel[i] = Id(m, mjOBJ_JOINT, wheels[i], &missing);
  ix->imu_site = Id(m, mjOBJ_SITE, "imu", &missing);
  ix->board_site = Id(m, mjOBJ_SITE, "board_imu", &missing);
  if (!missing.empty()) {
    *error = "model has no element named '" + missing + "'";
    return false;
  }
  const int pelvis_joint = m->body_jntadr[ix->pelvis_body];
  const int board_joint = m->body_jntadr[ix->board_body];
  if (pelvis_joint < 0 || m->jnt_type[pelvis_joint] != mjJNT_FREE || board_joint < 0 ||
      m->jnt_type[board_joint] != mjJNT_FREE) {
    *error = "bodies 'pelvis' and 'board' must each have a free joint";
    return false;
  }
  ix->pelvis_qpos = m->jnt_qposadr[pelvis_joint];
  ix->pelvis_dof = m->jnt_dofadr[pelvis_joint];
  ix->board_qpos = m->jnt_qposadr[board_joint];
  ix->board_dof = m->jnt_dofadr[board_joint];
  for (int i = 0; i < kNumMotors; ++i) {
    if (m->actuator_trntype[ix->actuator[i]] != mjTRN_JOINT) {
      *error = "actuator '" + std::string(kMotorNames[i]) + "' must drive a joint";
      return false;
    }
    const int j = m->actuator_trnid[2 * ix->actuator[i]];
    ix->motor_qpos[i] = m->jnt_qposadr[j];
    ix->motor_dof[i] = m->jnt_dofadr[j];
  }
  for (int i = 0; i < kNumLegJoints; ++i) {
    ix->joint_qpos[i] = m->jnt_qposadr[joint[i]];
    ix->joint_dof[i] = m->jnt_dofadr[joint[i]];
  }
  for (int i = 0; i < kNumSprings; ++i) {
    ix->spring_qpos[i] = m->jnt_qposadr[spring[i]];
    ix->spring_dof[i] = m->jnt_dofadr[spring[i]];
  }
  for (int i = 0; i < kNumContactPoints; ++i) ix->contact_body[i] = m->site_bodyid[ix->contact_site[i]];
  ix->pad_back_qpos = m->jnt_qposadr[pad_back];
  ix->pad_front_qpos = m->jnt_qposadr[pad_front];
  ix->pad_back_dof = m->jnt_dofadr[pad_back];
  ix->pad_front_dof = m->jnt_dofadr[pad_front];
  for (int i = 0; i < 4; ++i) ix->wheel_dof[i] = m->jnt_dofadr[wheel[i]];
  ix->imu_gyro_adr = SiteSensorAdr(m, mjSENS_GYRO, ix->imu_site);
  ix->imu_accel_adr = SiteSensorAdr(m, mjSENS_ACCELEROMETER, ix->imu_site);
  ix->board_gyro_adr = SiteSensorAdr(m, mjSENS_GYRO, ix->board_site);
  ix->board_accel_adr = SiteSensorAdr(m, mjSENS_ACCELEROMETER, ix->board_site);
  if (ix->imu_gyro_adr < 0 || ix->imu_accel_adr < 0 || ix->board_gyro_adr < 0 || ix->board_accel_adr < 0) {
    *error = "sites 'imu' and 'board_imu' each need a gyro and an accelerometer sensor";
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<CassieBoardSim> CassieBoardSim::Load(const std::string& scene_path, std::string* error) {
  MjModelAndData mj = LoadMjModelAndData(scene_path, error);
  if (!mj) {
    *error = "scene: " + *error;
    return nullptr;
  }
  SimIndex index;
  if (!ResolveIndex(mj.model.get(), &index, error)) {
    *error = "scene '" + scene_path + "': " + *error;
    return nullptr;
  }
  WheelRollingResistance rolling;
  FootBindings bindings;
  if (!rolling.Bind(mj.model.get(), error) || !bindings.Bind(mj.model.get(), error)) {
    *error = "scene '" + scene_path + "': " + *error;
    return nullptr;
  }
  return std::unique_ptr<CassieBoardSim>(
      new CassieBoardSim(std::move(mj.model), std::move(mj.data), index, rolling, bindings));
}

CassieBoardSim::CassieBoardSim(MjModelPtr model, MjDataPtr data, const SimIndex& index,
                               const WheelRollingResistance& rolling, const FootBindings& bindings)
    : model_(std::move(model)), data_(std::move(data)), index_(index), rolling_(rolling), bindings_(bindings) {
  mj_forward(model_.get(), data_.get());
}

bool CassieBoardSim::ResetToStandingPose(std::string* error) {
  mj_resetData(model_.get(), data_.get());
  bindings_.Release(model_.get());  // the stance is solved free of the bindings
  const int key = mj_name2id(model_.get(), mjOBJ_KEY, "stand");
  if (key >= 0) mj_resetDataKeyframe(model_.get(), data_.get(), key);
  const InitialPoseResult pose = SolveStandingPose(model_.get(), data_.get());
  if (!pose.ok) {
    *error = "standing pose: " + pose.error;
    return false;
  }
  mju_zero(data_->qvel, model_->nv);
  PlaceStanceAtStartPose();
  TiltStanceOntoSlope();
  mj_forward(model_.get(), data_.get());
  bindings_.Engage(model_.get(), data_.get());  // the feet held where they stand (when the scene binds them)
  rolling_.Update(model_.get(), data_.get());  // the wheels' friction from the standing loads
  mj_forward(model_.get(), data_.get());       // stands for mj_step1 of the first step
  CaptureFootForces();
  step_count_ = 0;
  psi_offset_ = WrapAngle(PelvisYaw() - BoardYaw());
  return true;
}

// The stance is solved with the board's centre above the origin, heading as in the keyframe: robot and board are
// turned together about the vertical through the board's centre and moved with it, on the still level ground
// (a slope's tilt comes after, about world x through the origin, and carries them onto the tilted plane).
void CassieBoardSim::PlaceStanceAtStartPose() {
  if (!has_start_pose_) return;
  const double turn = start_heading_ - BoardYaw();
  const mjtNum yaw[4] = {std::cos(0.5 * turn), 0.0, 0.0, std::sin(0.5 * turn)};
  const mjtNum centre[3] = {data_->qpos[index_.board_qpos], data_->qpos[index_.board_qpos + 1], 0.0};
  for (const int adr : {index_.pelvis_qpos, index_.board_qpos}) {
    mjtNum* pos = data_->qpos + adr;
    mjtNum from_centre[3], turned[3];
    mju_sub3(from_centre, pos, centre);
    mju_rotVecQuat(turned, from_centre, yaw);
    pos[0] = start_x_ + turned[0];
    pos[1] = start_y_ + turned[1];
    pos[2] = turned[2];
    mjtNum quat[4];
    mju_mulQuat(quat, yaw, pos + 3);
    mju_copy4(pos + 3, quat);
  }
  mj_forward(model_.get(), data_.get());
}

// The stance is solved on level ground with the board's centre above the origin; the ground plane passes through the
// origin, so turning robot and board together about world x by the slope puts the wheels on the tilted plane. The
// rider starts leaning with the board (1 deg per 0.0175 rad) and the balance controller stands it up.
void CassieBoardSim::TiltStanceOntoSlope() {
  if (slope_ == 0.0) return;
  const mjtNum tilt[4] = {std::cos(0.5 * slope_), std::sin(0.5 * slope_), 0.0, 0.0};
  for (const int adr : {index_.pelvis_qpos, index_.board_qpos}) {
    mjtNum* pos = data_->qpos + adr;
    mjtNum turned[3];
    mju_rotVecQuat(turned, pos, tilt);
    mju_copy3(pos, turned);
    mjtNum quat[4];
    mju_mulQuat(quat, tilt, pos + 3);
    mju_copy4(pos + 3, quat);
  }
}

void CassieBoardSim::SetInitialSpeed(double speed) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const mjtNum* bmat = d->xmat + 9 * index_.board_body;
  const mjtNum dir[3] = {bmat[0], bmat[3], bmat[6]};  // board x axis in the world
  for (int i = 0; i < 3; ++i) {
    d->qvel[index_.pelvis_dof + i] = speed * dir[i];
    d->qvel[index_.board_dof + i] = speed * dir[i];
  }
  for (int w = 0; w < 4; ++w) {
    const int dof = index_.wheel_dof[w];
    const int body = m->dof_bodyid[dof];
    const int geom = m->body_geomadr[body];
    if (geom < 0) continue;
    const double radius = m->geom_size[3 * geom];
    // Rolling without slip: v = w r (a x z) for a wheel of axis a touching the ground below its centre.
    const int jnt = m->dof_jntid[dof];
    mjtNum axis[3];
    mju_rotVecMat(axis, m->jnt_axis + 3 * jnt, d->xmat + 9 * body);
    const double along = axis[1] * dir[0] - axis[0] * dir[1];  // (a x z) . dir
    if (std::fabs(along) > 1e-6) d->qvel[dof] = speed / (radius * along);
  }
  mj_forward(m, d);
  CaptureFootForces();
}

void CassieBoardSim::SetMotorTorques(const std::array<double, kNumMotors>& torque) {
  bool finite = true;
  for (double t : torque) finite = finite && std::isfinite(t);
  for (int i = 0; i < kNumMotors; ++i) {
    const int a = index_.actuator[i];
    const double gear = model_->actuator_gear[6 * a];
    double ctrl = finite ? torque[i] / gear : 0.0;
    if (model_->actuator_ctrllimited[a])
      ctrl = mju_clip(ctrl, model_->actuator_ctrlrange[2 * a], model_->actuator_ctrlrange[2 * a + 1]);
    data_->ctrl[a] = ctrl;
  }
}

void CassieBoardSim::SetPelvisForce(double fx, double fy, double fz) {
  mjtNum* f = data_->xfrc_applied + 6 * index_.pelvis_body;
  f[0] = fx;
  f[1] = fy;
  f[2] = fz;
}

void CassieBoardSim::SetPelvisTorque(double tx, double ty, double tz) {
  mjtNum* f = data_->xfrc_applied + 6 * index_.pelvis_body;
  f[3] = tx;
  f[4] = ty;
  f[5] = tz;
}

// Control hook as in MuJoCo's own split step: the state for the readings was computed by mj_step1; mj_step2 applies
// the controls and integrates, and mj_step1 prepares the next readings.
void CassieBoardSim::Step() {
  mj_step2(model_.get(), data_.get());
  CaptureFootForces();
  bindings_.Update(model_.get(), data_.get());  // a binding past its strength breaks before the next solve
  // The wheels' dry friction for the next solve, from the loads of this one (mj_step1 builds the constraints).
  rolling_.Update(model_.get(), data_.get());
  mj_step1(model_.get(), data_.get());
  ++step_count_;
}

void CassieBoardSim::CaptureFootForces() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  foot_force_.fill(0.0);
  foot_in_contact_.fill(false);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
    int best = -1;
    double best_dist = 0.05;
    for (int p = 0; p < kNumContactPoints; ++p) {
      if (b1 != index_.contact_body[p] && b2 != index_.contact_body[p]) continue;
      const mjtNum* s = d->site_xpos + 3 * index_.contact_site[p];
      const double dist = mju_dist3(con.pos, s);
      if (dist < best_dist) best = p, best_dist = dist;
    }
    if (best < 0) continue;
    mjtNum local[6], world[3];
    mj_contactForce(m, d, c, local);
    mju_mulMatTVec(world, con.frame, local, 3, 3);
    const double sign = world[2] < 0 ? -1.0 : 1.0;  // a contact only pushes: the pad pushes the foot up
    for (int k = 0; k < 3; ++k) foot_force_[3 * best + k] += sign * world[k];
    foot_in_contact_[best] = true;
  }
}

int64_t CassieBoardSim::warning_count() const {
  int64_t n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += data_->warning[i].number;
  return n;
}

double CassieBoardSim::PelvisYaw() const { return YawOfXAxis(data_->xmat + 9 * index_.pelvis_body); }
double CassieBoardSim::BoardYaw() const { return YawOfXAxis(data_->xmat + 9 * index_.board_body); }

void CassieBoardSim::ReadRobotOutput(robot_output_t* out) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  out->utime = static_cast<int64_t>(std::llround(d->time * 1e6));
  for (int i = 0; i < kNumMotors; ++i) {
    const int a = index_.actuator[i];
    out->motor_position[i] = d->qpos[index_.motor_qpos[i]];
    out->motor_velocity[i] = d->qvel[index_.motor_dof[i]];
    out->motor_torque[i] = d->actuator_force[a] * m->actuator_gear[6 * a];
    out->motor_torque_limit[i] = kMotorTorqueLimit[i];
  }
  const std::array<Joint, kNumEncoders> encoder_joint = {kLeftShin,  kLeftTarsus,  kLeftToe,
                                                         kRightShin, kRightTarsus, kRightToe};
  for (int i = 0; i < kNumEncoders; ++i) {
    out->joint_position[i] = d->qpos[index_.joint_qpos[encoder_joint[i]]];
    out->joint_velocity[i] = d->qvel[index_.joint_dof[encoder_joint[i]]];
  }
  out->imu_data_good = true;
  mju_mat2Quat(out->imu_orientation, d->site_xmat + 9 * index_.imu_site);
  for (int i = 0; i < 3; ++i) {
    out->imu_angular_velocity[i] = d->sensordata[index_.imu_gyro_adr + i];
    out->imu_linear_acceleration[i] = d->sensordata[index_.imu_accel_adr + i];
    out->imu_magnetic_field[i] = 0.0;
  }
  out->radio_signal_good = true;
  for (double& c : out->radio_channel) c = 0.0;
  out->radio_channel[8] = 1.0;  // safe-torque-off switch released: torques allowed
  out->is_calibrated = true;
  for (int16_t& msg : out->messages) msg = 0;
}

void CassieBoardSim::ReadBoardSensors(board_sensors_t* out) const {
  const mjData* d = data_.get();
  out->utime = static_cast<int64_t>(std::llround(d->time * 1e6));
  out->pad_angle_back = d->qpos[index_.pad_back_qpos];
  out->pad_angle_front = d->qpos[index_.pad_front_qpos];
  for (int i = 0; i < 4; ++i) out->wheel_speed[i] = d->qvel[index_.wheel_dof[i]];
  for (int i = 0; i < 3; ++i) {
    out->gyro[i] = d->sensordata[index_.board_gyro_adr + i];
    out->accel[i] = d->sensordata[index_.board_accel_adr + i];
  }
}

void CassieBoardSim::ReadGroundTruth(ground_truth_t* out) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  out->utime = static_cast<int64_t>(std::llround(d->time * 1e6));
  out->step = step_count_;
  const mjtNum* pq = d->qpos + index_.pelvis_qpos;
  const mjtNum* pv = d->qvel + index_.pelvis_dof;
  for (int i = 0; i < 3; ++i) {
    out->pelvis_position[i] = pq[i];
    out->pelvis_velocity[i] = pv[i];            // free joint: linear velocity in the world frame
    out->pelvis_angular_velocity[i] = pv[3 + i];  // angular velocity in the body frame
  }
  for (int i = 0; i < 4; ++i) out->pelvis_orientation[i] = pq[3 + i];
  for (int i = 0; i < kNumLegJoints; ++i) {
    out->joint_position[i] = d->qpos[index_.joint_qpos[i]];
    out->joint_velocity[i] = d->qvel[index_.joint_dof[i]];
  }
  for (int i = 0; i < kNumSprings; ++i) out->spring_deflection[i] = d->qpos[index_.spring_qpos[i]];

  const mjtNum* bq = d->qpos + index_.board_qpos;
  const mjtNum* bv = d->qvel + index_.board_dof;
  for (int i = 0; i < 3; ++i) {
    out->board_position[i] = bq[i];
    out->board_velocity[i] = bv[i];
    out->board_angular_velocity[i] = bv[3 + i];
  }
  for (int i = 0; i < 4; ++i) out->board_orientation[i] = bq[3 + i];

  // Planar snakeboard coordinates and rates. Yaw rates are the world-z components of the angular velocities.
  const mjtNum* bmat = d->xmat + 9 * index_.board_body;
  const mjtNum* pmat = d->xmat + 9 * index_.pelvis_body;
  const double board_yaw_rate = bmat[6] * bv[3] + bmat[7] * bv[4] + bmat[8] * bv[5];
  const double pelvis_yaw_rate = pmat[6] * pv[3] + pmat[7] * pv[4] + pmat[8] * pv[5];
  const double theta = BoardYaw();
  out->board_planar[0] = bq[0];
  out->board_planar[1] = bq[1];
  out->board_planar[2] = theta;
  out->board_planar[3] = WrapAngle(PelvisYaw() - theta - psi_offset_);
  out->board_planar[4] = d->qpos[index_.pad_back_qpos];
  out->board_planar[5] = d->qpos[index_.pad_front_qpos];
  out->board_planar_rate[0] = bv[0];
  out->board_planar_rate[1] = bv[1];
  out->board_planar_rate[2] = board_yaw_rate;
  out->board_planar_rate[3] = pelvis_yaw_rate - board_yaw_rate;
  out->board_planar_rate[4] = d->qvel[index_.pad_back_dof];
  out->board_planar_rate[5] = d->qvel[index_.pad_front_dof];

  for (int i = 0; i < 3; ++i) out->com_position[i] = d->subtree_com[3 * index_.pelvis_body + i];

  for (int i = 0; i < 3 * kNumContactPoints; ++i) out->foot_force[i] = foot_force_[i];
  for (int i = 0; i < kNumContactPoints; ++i) out->foot_in_contact[i] = foot_in_contact_[i];
  for (int i = 0; i < kNumMotors; ++i) {
    const int a = index_.actuator[i];
    out->applied_torque[i] = d->actuator_force[a] * m->actuator_gear[6 * a];
  }
  out->nq = m->nq;
  out->nv = m->nv;
  out->qpos.assign(d->qpos, d->qpos + m->nq);  // sizes never change: no allocation after the first call
  out->qvel.assign(d->qvel, d->qvel + m->nv);
}

}  // namespace csb
