#include "csb/cassie_board_sim/initial_pose.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "csb/cassie_joints.h"
#include "csb/mujoco/mujoco_handles.h"

namespace csb {
namespace {

// Model elements the solve relies on (names written in models/cassie.xml and models/snakeboard.xml).
constexpr const char* kKeyframe = "stand";
constexpr const char* kPelvisBody = "pelvis";
constexpr const char* kBoardBody = "board";
// Contact spheres in csb::ContactPoint order, and the pad each one stands on: the left foot on the front pad.
constexpr std::array<const char*, kNumContactPoints> kContactGeoms = {"left_toe_contact", "left_heel_contact",
                                                                      "right_toe_contact", "right_heel_contact"};
constexpr std::array<const char*, kNumContactPoints> kContactPadGeoms = {"pad_front_top", "pad_front_top",
                                                                         "pad_back_top", "pad_back_top"};
constexpr std::array<const char*, 4> kWheelGeoms = {"wheel_back_left", "wheel_back_right", "wheel_front_left",
                                                    "wheel_front_right"};
// Held at their rest angle (0) by the solve.
constexpr std::array<const char*, 4> kSpringJoints = {"left_shin", "left_heel_spring", "right_shin",
                                                      "right_heel_spring"};

// Weight of the pull towards the keyframe in the first pass; the second pass drops it so that the constraints
// are met to round-off from a pose near the keyframe.
constexpr double kKeyframeWeight = 1e-2;

struct SceneIndex {
  int key = -1;
  int pelvis_body = -1;
  int board_body = -1;
  int ground_geom = -1;
  std::array<int, kNumContactPoints> contact_geom{};
  std::array<int, kNumContactPoints> pad_geom{};
  std::array<int, 4> wheel_geom{};
  std::vector<int> loops;      // connect equality constraints of Cassie
  std::vector<int> free_dofs;  // dofs the solve moves: pelvis translation and the non-spring leg joints
};

bool Lookup(const mjModel* m, mjtObj type, const char* name, int* id, std::string* error) {
  *id = mj_name2id(m, type, name);
  if (*id < 0) *error += std::string(error->empty() ? "" : ", ") + "missing " + name;
  return *id >= 0;
}

bool InSubtree(const mjModel* m, int body, int root) {
  for (; body > 0; body = m->body_parentid[body]) {
    if (body == root) return true;
  }
  return false;
}

bool IsSpring(const mjModel* m, int joint) {
  for (const char* name : kSpringJoints) {
    if (mj_name2id(m, mjOBJ_JOINT, name) == joint) return true;
  }
  return false;
}

int FindGroundPlane(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 && m->geom_type[g] == mjGEOM_PLANE) return g;
  }
  return -1;
}

void CollectFreeDofs(const mjModel* m, SceneIndex* ix) {
  for (int j = 0; j < m->njnt; ++j) {
    if (!InSubtree(m, m->jnt_bodyid[j], ix->pelvis_body) || IsSpring(m, j)) continue;
    const int adr = m->jnt_dofadr[j];
    switch (m->jnt_type[j]) {
      case mjJNT_FREE:  // translation only: the pelvis orientation stays as in the keyframe
        for (int k = 0; k < 3; ++k) ix->free_dofs.push_back(adr + k);
        break;
      case mjJNT_BALL:
        for (int k = 0; k < 3; ++k) ix->free_dofs.push_back(adr + k);
        break;
      default:
        ix->free_dofs.push_back(adr);
    }
  }
}

bool BuildIndex(const mjModel* m, SceneIndex* ix, std::string* error) {
  bool ok = Lookup(m, mjOBJ_KEY, kKeyframe, &ix->key, error);
  ok &= Lookup(m, mjOBJ_BODY, kPelvisBody, &ix->pelvis_body, error);
  ok &= Lookup(m, mjOBJ_BODY, kBoardBody, &ix->board_body, error);
  for (int i = 0; i < kNumContactPoints; ++i) {
    ok &= Lookup(m, mjOBJ_GEOM, kContactGeoms[i], &ix->contact_geom[i], error);
    ok &= Lookup(m, mjOBJ_GEOM, kContactPadGeoms[i], &ix->pad_geom[i], error);
  }
  for (size_t i = 0; i < kWheelGeoms.size(); ++i) ok &= Lookup(m, mjOBJ_GEOM, kWheelGeoms[i], &ix->wheel_geom[i], error);
  ix->ground_geom = FindGroundPlane(m);
  if (ix->ground_geom < 0) {
    *error += std::string(error->empty() ? "" : ", ") + "no ground plane";
    ok = false;
  }
  if (!ok) return false;
  if (m->jnt_type[m->body_jntadr[ix->board_body]] != mjJNT_FREE) {
    *error = "board has no free joint";
    return false;
  }
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] == mjEQ_CONNECT && InSubtree(m, m->eq_obj1id[e], ix->pelvis_body)) ix->loops.push_back(e);
  }
  CollectFreeDofs(m, ix);
  return true;
}

// World position of a point given in a body's frame.
void BodyPoint(const mjData* d, int body, const mjtNum local[3], mjtNum world[3]) {
  mju_rotVecMat(world, local, d->xmat + 9 * body);
  mju_addTo3(world, d->xpos + 3 * body);
}

// Anchor-to-anchor vector of a connect constraint (MuJoCo keeps the body2 anchor in eq_data[3..5]).
void LoopResidual(const mjModel* m, const mjData* d, int eq, mjtNum out[3]) {
  mjtNum p1[3], p2[3];
  BodyPoint(d, m->eq_obj1id[eq], m->eq_data + mjNEQDATA * eq, p1);
  BodyPoint(d, m->eq_obj2id[eq], m->eq_data + mjNEQDATA * eq + 3, p2);
  mju_sub3(out, p1, p2);
}

// Centre of a box geom's top face and the face's axes (columns of the geom frame: x, y, normal).
void PadTop(const mjModel* m, const mjData* d, int geom, mjtNum centre[3], mjtNum axes[9]) {
  mju_transpose(axes, d->geom_xmat + 9 * geom, 3, 3);  // rows of axes = geom x, y, z in world
  mju_scl3(centre, axes + 6, m->geom_size[3 * geom + 2]);
  mju_addTo3(centre, d->geom_xpos + 3 * geom);
}

// Signed gap between contact sphere i and the top of its pad (0 = touching).
double ContactGap(const mjModel* m, const mjData* d, const SceneIndex& ix, int i) {
  mjtNum centre[3], axes[9], rel[3];
  PadTop(m, d, ix.pad_geom[i], centre, axes);
  mju_sub3(rel, d->geom_xpos + 3 * ix.contact_geom[i], centre);
  return mju_dot3(rel, axes + 6) - m->geom_size[3 * ix.contact_geom[i]];
}

// In-plane offset of the foot (midpoint of its two spheres) from the centre of its pad top.
void FootOffset(const mjModel* m, const mjData* d, const SceneIndex& ix, int toe, mjtNum out[2]) {
  mjtNum centre[3], axes[9], mid[3], rel[3];
  PadTop(m, d, ix.pad_geom[toe], centre, axes);
  mju_add3(mid, d->geom_xpos + 3 * ix.contact_geom[toe], d->geom_xpos + 3 * ix.contact_geom[toe + 1]);
  mju_scl3(mid, mid, 0.5);
  mju_sub3(rel, mid, centre);
  out[0] = mju_dot3(rel, axes);
  out[1] = mju_dot3(rel, axes + 3);
}

// Sets the board upright on the ground plane, heading (projected) and pad angles as in d, wheels touching.
void PlaceBoardOnGround(const mjModel* m, mjData* d, const SceneIndex& ix) {
  const int qadr = m->jnt_qposadr[m->body_jntadr[ix.board_body]];
  mjtNum* pos = d->qpos + qadr;
  mjtNum* quat = d->qpos + qadr + 3;
  mj_kinematics(m, d);
  const mjtNum* ground = d->geom_xmat + 9 * ix.ground_geom;
  const mjtNum normal[3] = {ground[2], ground[5], ground[8]};
  mjtNum heading[3] = {d->xmat[9 * ix.board_body], d->xmat[9 * ix.board_body + 3], d->xmat[9 * ix.board_body + 6]};
  mjtNum side[3], rot[9];
  mju_addToScl3(heading, normal, -mju_dot3(heading, normal));
  mju_normalize3(heading);
  mju_cross(side, normal, heading);
  for (int r = 0; r < 3; ++r) {
    rot[3 * r] = heading[r];
    rot[3 * r + 1] = side[r];
    rot[3 * r + 2] = normal[r];
  }
  mju_mat2Quat(quat, rot);
  mj_kinematics(m, d);
  double lowest = mjMAXVAL;
  for (int g : ix.wheel_geom) {
    mjtNum rel[3];
    mju_sub3(rel, d->geom_xpos + 3 * g, d->geom_xpos + 3 * ix.ground_geom);
    lowest = std::fmin(lowest, mju_dot3(rel, normal) - m->geom_size[3 * g]);
  }
  mju_addToScl3(pos, normal, -lowest);
}

// Residuals of the standing pose as a function of the free dofs' displacement from the start pose.
class StandingResiduals {
 public:
  StandingResiduals(const mjModel* m, const SceneIndex& ix, const mjtNum* start_qpos, double keyframe_weight)
      : m_(m), ix_(ix), start_(start_qpos, start_qpos + m->nq), weight_(keyframe_weight), data_(MakeMjData(m)),
        qvel_(m->nv, 0.0) {}

  int NumResiduals() const { return 3 * static_cast<int>(ix_.loops.size()) + 2 * kNumContactPoints + NumFree(); }
  int NumFree() const { return static_cast<int>(ix_.free_dofs.size()); }

  // Pose for a displacement x of the free dofs.
  void Pose(const double* x, mjtNum* qpos) const {
    for (int k = 0; k < NumFree(); ++k) qvel_[ix_.free_dofs[k]] = x[k];
    mju_copy(qpos, start_.data(), m_->nq);
    mj_integratePos(m_, qpos, qvel_.data(), 1.0);
  }

  bool operator()(double const* const* params, double* residuals) const {
    Pose(params[0], data_->qpos);
    mj_kinematics(m_, data_.get());
    double* r = residuals;
    for (int eq : ix_.loops) {
      LoopResidual(m_, data_.get(), eq, r);
      r += 3;
    }
    for (int i = 0; i < kNumContactPoints; ++i) *r++ = ContactGap(m_, data_.get(), ix_, i);
    for (int toe : {kLeftToePoint, kRightToePoint}) {
      FootOffset(m_, data_.get(), ix_, toe, r);
      r += 2;
    }
    for (int k = 0; k < NumFree(); ++k) *r++ = weight_ * params[0][k];
    return true;
  }

 private:
  const mjModel* m_;
  const SceneIndex& ix_;
  std::vector<mjtNum> start_;
  double weight_;
  MjDataPtr data_;
  mutable std::vector<mjtNum> qvel_;
};

// One least-squares pass from the pose in d; writes the solution into d->qpos. False if Ceres gave up.
bool SolvePass(const mjModel* m, const SceneIndex& ix, double keyframe_weight, mjData* d) {
  auto* residuals = new StandingResiduals(m, ix, d->qpos, keyframe_weight);
  std::vector<double> x(residuals->NumFree(), 0.0);
  auto* cost = new ceres::DynamicNumericDiffCostFunction<StandingResiduals, ceres::CENTRAL>(residuals);
  cost->AddParameterBlock(residuals->NumFree());
  cost->SetNumResiduals(residuals->NumResiduals());
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  residuals->Pose(x.data(), d->qpos);
  return summary.IsSolutionUsable();
}

void Measure(const mjModel* m, mjData* d, const SceneIndex& ix, InitialPoseResult* result) {
  mj_forward(m, d);
  result->max_loop_residual_m = 0;
  result->max_foot_height_error_m = 0;
  for (int eq : ix.loops) {
    mjtNum r[3];
    LoopResidual(m, d, eq, r);
    result->max_loop_residual_m = std::fmax(result->max_loop_residual_m, mju_norm3(r));
  }
  for (int i = 0; i < kNumContactPoints; ++i) {
    result->max_foot_height_error_m = std::fmax(result->max_foot_height_error_m, std::fabs(ContactGap(m, d, ix, i)));
  }
}

}  // namespace

InitialPoseResult SolveStandingPose(const mjModel* m, mjData* d) {
  InitialPoseResult result;
  SceneIndex ix;
  if (!BuildIndex(m, &ix, &result.error)) return result;
  mj_resetDataKeyframe(m, d, ix.key);
  for (const char* name : kSpringJoints) d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name)]] = 0.0;
  PlaceBoardOnGround(m, d, ix);
  const bool converged = SolvePass(m, ix, kKeyframeWeight, d) && SolvePass(m, ix, 0.0, d);
  mju_zero(d->qvel, m->nv);
  mju_zero(d->ctrl, m->nu);
  if (m->na > 0) mju_zero(d->act, m->na);
  Measure(m, d, ix, &result);
  const bool within = result.max_loop_residual_m < kStandingPoseTolerance &&
                      result.max_foot_height_error_m < kStandingPoseTolerance;
  result.ok = converged && within && std::isfinite(result.max_loop_residual_m);
  if (!converged) {
    result.error = "least-squares solve did not converge";
  } else if (!result.ok) {
    result.error = "residuals above tolerance: loop " + std::to_string(result.max_loop_residual_m) +
                   " m, foot height " + std::to_string(result.max_foot_height_error_m) + " m";
  }
  return result;
}

}  // namespace csb
