#include "csb/cassie_board_sim/model_variation.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "csb/cassie_board_sim/foot_bindings.h"
#include "csb/cassie_board_sim/wheel_rolling_resistance.h"

namespace csb {
namespace {

bool InBoardSubtree(const mjModel* m, int body, int board) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == board) return true;
  return false;
}

}  // namespace

// MuJoCo takes the larger friction of the two geoms in contact: both sides, pads and foot contacts, get the value.
bool SetPadContactFriction(double mu, mjModel* m, std::string* error) {
  static const char* const kGeoms[] = {"pad_front_top",    "pad_back_top",      "left_toe_contact",
                                       "left_heel_contact", "right_toe_contact", "right_heel_contact"};
  for (const char* name : kGeoms) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name);
    if (g < 0) {
      *error = std::string("scene has no geom '") + name + "'";
      return false;
    }
    m->geom_friction[3 * g] = mu;
  }
  return true;
}

namespace {

bool ScaleBoardMass(double kg, mjModel* m, mjData* d, std::string* error) {
  const int board = mj_name2id(m, mjOBJ_BODY, "board");
  const double current = BoardMass(m);
  if (board < 0 || current <= 0) {
    *error = "scene has no body 'board' with mass";
    return false;
  }
  // Mass and inertia scale together: the same shapes, denser.
  const double scale = kg / current;
  for (int b = 1; b < m->nbody; ++b) {
    if (!InBoardSubtree(m, b, board)) continue;
    m->body_mass[b] *= scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= scale;
  }
  mj_setConst(m, d);
  return true;
}

// The plane's orientation is a compiled constant of the world body's geom: MuJoCo recomputes its frame from it at
// every step (once it no longer shares the world's frame), so setting it here is the same as writing the tilt into
// the scene file.
bool TiltGround(double slope, mjModel* m, std::string* error) {
  const int g = mj_name2id(m, mjOBJ_GEOM, "ground");
  if (g < 0 || m->geom_type[g] != mjGEOM_PLANE || m->geom_bodyid[g] != 0) {
    *error = "scene has no ground plane 'ground' in the world body";
    return false;
  }
  mjtNum* q = m->geom_quat + 4 * g;
  q[0] = std::cos(0.5 * slope), q[1] = std::sin(0.5 * slope), q[2] = q[3] = 0.0;
  m->geom_pos[3 * g] = m->geom_pos[3 * g + 1] = m->geom_pos[3 * g + 2] = 0.0;
  // Compiled level, the plane was marked as sharing the world's frame, and MuJoCo would go on copying that frame.
  m->geom_sameframe[g] = 0;
  return true;
}


bool InRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The pelvis and every body below it: the robot.
bool IsRobotBody(const mjModel* m, int body) {
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
  return pelvis >= 0 && InBoardSubtree(m, body, pelvis);
}

bool ScaleBodyMasses(const ModelVariation& v, mjModel* m, std::string* error) {
  for (const auto& [name, scale] : v.body_mass_scale) {
    if (!InRange(scale, 0.5, 2.0)) {
      *error = "body mass scale of '" + name + "' must be in [0.5, 2], got " + Num(scale);
      return false;
    }
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (b < 0 || !IsRobotBody(m, b)) {
      *error = "body mass scale: the scene has no robot body '" + name + "'";
      return false;
    }
    m->body_mass[b] *= scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= scale;
  }
  return true;
}

bool ShiftPelvisCom(const std::array<double, 3>& offset, mjModel* m, std::string* error) {
  for (double o : offset) {
    if (!InRange(o, -0.05, 0.05)) {
      *error = "pelvis centre-of-mass offset must be within +-0.05 m on each axis";
      return false;
    }
  }
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (pelvis < 0) {
    *error = "scene has no body 'pelvis'";
    return false;
  }
  for (int k = 0; k < 3; ++k) m->body_ipos[3 * pelvis + k] += offset[k];
  return true;
}

// A motor's torque constant: the actuator's gain, so that the same command gives the scaled torque up to the
// scaled limit (the command is clipped to ctrlrange before the gain).
bool ScaleMotorTorques(const std::array<double, kNumMotors>& scale, mjModel* m, std::string* error) {
  for (int i = 0; i < kNumMotors; ++i) {
    if (!InRange(scale[i], 0.5, 1.5)) {
      *error = "motor torque scale of " + std::string(kMotorNames[i]) + " must be in [0.5, 1.5], got " +
               Num(scale[i]);
      return false;
    }
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, std::string(kMotorNames[i]).c_str());
    if (a < 0 || m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] != mjBIAS_NONE) {
      *error = "scene has no motor '" + std::string(kMotorNames[i]) + "' with a fixed gain";
      return false;
    }
    m->actuator_gainprm[mjNGAIN * a] *= scale[i];
  }
  return true;
}

// Damping and dry friction of the hinges of the robot and of the pad pivots; the wheels' dry friction is their
// rolling resistance (wheel_rolling_resistance.h), set from their loads.
bool ScaleJointLosses(double damping, double friction, mjModel* m, std::string* error) {
  if (!InRange(damping, 0.1, 10.0) || !InRange(friction, 0.1, 10.0)) {
    *error = "joint damping and friction scales must be in [0.1, 10]";
    return false;
  }
  const int pad_back = mj_name2id(m, mjOBJ_JOINT, "pad_back"), pad_front = mj_name2id(m, mjOBJ_JOINT, "pad_front");
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) continue;
    if (!IsRobotBody(m, m->jnt_bodyid[j]) && j != pad_back && j != pad_front) continue;
    const int dofs = m->jnt_type[j] == mjJNT_BALL ? 3 : 1;
    for (int k = 0; k < dofs; ++k) {
      m->dof_damping[m->jnt_dofadr[j] + k] *= damping;
      m->dof_frictionloss[m->jnt_dofadr[j] + k] *= friction;
    }
  }
  return true;
}

bool ScaleSprings(double scale, mjModel* m, std::string* error) {
  if (!InRange(scale, 0.5, 2.0)) {
    *error = "spring stiffness scale must be in [0.5, 2], got " + Num(scale);
    return false;
  }
  for (const char* name : {"left_shin", "left_heel_spring", "right_shin", "right_heel_spring"}) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name);
    if (j < 0) {
      *error = std::string("scene has no spring joint '") + name + "'";
      return false;
    }
    m->jnt_stiffness[j] *= scale;
  }
  return true;
}

// Both pad pivots moved along the board's axis, away from its centre by `offset`.
bool MovePads(double offset, mjModel* m, std::string* error) {
  if (!InRange(offset, -0.02, 0.02)) {
    *error = "pad offset must be within +-0.02 m, got " + Num(offset);
    return false;
  }
  for (const char* name : {"pad_back", "pad_front"}) {
    const int b = mj_name2id(m, mjOBJ_BODY, name);
    if (b < 0) {
      *error = std::string("scene has no body '") + name + "'";
      return false;
    }
    double* x = m->body_pos + 3 * b;
    x[0] += x[0] < 0 ? -offset : offset;
  }
  return true;
}

// Uniform in [lo, hi) from the generator's raw bits: the same numbers with every standard library.
double Uniform(std::mt19937_64* rng, double lo, double hi) {
  const double u = static_cast<double>((*rng)() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}
double LogUniform(std::mt19937_64* rng, double lo, double hi) {
  return std::exp(Uniform(rng, std::log(lo), std::log(hi)));
}

}  // namespace

double BoardMass(const mjModel* m) {
  const int board = mj_name2id(m, mjOBJ_BODY, "board");
  if (board < 0) return 0.0;
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b)
    if (InBoardSubtree(m, b, board)) mass += m->body_mass[b];
  return mass;
}

bool ApplyModelVariation(const ModelVariation& v, mjModel* m, mjData* d, std::string* error) {
  if (!(v.pad_friction < 0)) {  // NaN too: refused below
    if (!std::isfinite(v.pad_friction) || v.pad_friction <= 0 || v.pad_friction > 3) {
      *error = "pad friction must be in (0, 3]";
      return false;
    }
    if (!SetPadContactFriction(v.pad_friction, m, error)) return false;
  }
  if (!(v.board_mass < 0)) {
    if (!std::isfinite(v.board_mass) || v.board_mass <= 0 || v.board_mass > 50) {
      *error = "board mass must be in (0, 50] kg";
      return false;
    }
    if (!ScaleBoardMass(v.board_mass, m, d, error)) return false;
  }
  if (!std::isnan(v.rolling_resistance)) {
    if (!std::isfinite(v.rolling_resistance) || v.rolling_resistance < 0 || v.rolling_resistance > 0.1) {
      *error = "rolling resistance must be in [0, 0.1]";
      return false;
    }
    if (!SetSceneRollingResistance(v.rolling_resistance, m, error)) return false;
  }
  if (!std::isnan(v.binding_strength)) {
    if (!std::isfinite(v.binding_strength) || v.binding_strength < 0 || v.binding_strength > 1e4) {
      *error = "binding strength must be in [0, 10000] N";
      return false;
    }
    if (!SetSceneBindingStrength(v.binding_strength, m, error)) return false;
  }
  if (!std::isnan(v.slope)) {
    if (!std::isfinite(v.slope) || std::fabs(v.slope) > 0.2) {
      *error = "slope must be within +-0.2 rad";
      return false;
    }
    if (!TiltGround(v.slope, m, error)) return false;
  }
  // Each part only when it changes something: a scene without the robot (the board alone) takes the others.
  const ModelVariation none;
  if (!ScaleBodyMasses(v, m, error)) return false;
  if (v.pelvis_com_offset != none.pelvis_com_offset && !ShiftPelvisCom(v.pelvis_com_offset, m, error)) return false;
  if (v.motor_torque_scale != none.motor_torque_scale && !ScaleMotorTorques(v.motor_torque_scale, m, error))
    return false;
  if ((v.joint_damping_scale != 1.0 || v.joint_friction_scale != 1.0) &&
      !ScaleJointLosses(v.joint_damping_scale, v.joint_friction_scale, m, error))
    return false;
  if (v.spring_stiffness_scale != 1.0 && !ScaleSprings(v.spring_stiffness_scale, m, error)) return false;
  if (v.pad_offset != 0.0 && !MovePads(v.pad_offset, m, error)) return false;
  if (!CheckLoopVariation(v, error)) return false;
  mj_setConst(m, d);  // the masses, the pads' places and the springs' rest forces enter derived constants
  return true;
}

bool CheckLoopVariation(const ModelVariation& v, std::string* error) {
  for (double b : v.gyro_bias) {
    if (!InRange(b, -0.05, 0.05)) {
      *error = "gyro bias must be within +-0.05 rad/s on each axis, got " + Num(b);
      return false;
    }
  }
  for (double o : v.motor_encoder_offset) {
    if (!InRange(o, -0.01, 0.01)) {
      *error = "motor encoder offsets must be within +-0.01 rad, got " + Num(o);
      return false;
    }
  }
  for (double o : v.joint_encoder_offset) {
    if (!InRange(o, -0.01, 0.01)) {
      *error = "joint encoder offsets must be within +-0.01 rad, got " + Num(o);
      return false;
    }
  }
  if (!InRange(v.transport_delay_s, 0.0, 0.01)) {
    *error = "transport delay must be in [0, 0.01] s, got " + Num(v.transport_delay_s);
    return false;
  }
  return true;
}

int DelayStepsOf(const ModelVariation& v, double timestep_s) {
  return static_cast<int>(std::lround(v.transport_delay_s / timestep_s));
}

ModelVariation DrawModelVariation(const mjModel* m, uint64_t seed) {
  std::mt19937_64 rng(seed);
  ModelVariation v;
  // The order of the draws is part of the format: a seed names the same variation for as long as it holds.
  for (int b = 1; b < m->nbody; ++b) {
    if (!IsRobotBody(m, b) || m->body_mass[b] <= 0) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    const double scale = Uniform(&rng, 0.9, 1.1);
    if (name != nullptr) v.body_mass_scale.emplace_back(name, scale);
  }
  for (double& o : v.pelvis_com_offset) o = Uniform(&rng, -0.02, 0.02);
  for (double& s : v.motor_torque_scale) s = Uniform(&rng, 0.9, 1.1);
  v.joint_damping_scale = LogUniform(&rng, 0.5, 2.0);
  v.joint_friction_scale = LogUniform(&rng, 0.5, 2.0);
  v.spring_stiffness_scale = Uniform(&rng, 0.85, 1.15);
  v.pad_friction = Uniform(&rng, 0.5, 1.2);
  v.board_mass = Uniform(&rng, 2.0, 5.0);
  v.pad_offset = Uniform(&rng, -0.005, 0.005);
  v.rolling_resistance = Uniform(&rng, 0.002, 0.01);
  constexpr double kGyroBias = 0.5 * M_PI / 180.0;  // rad/s: VN-100 turn-on bias, uncalibrated (docs/campaigns.md)
  for (double& b : v.gyro_bias) b = Uniform(&rng, -kGyroBias, kGyroBias);
  constexpr double kEncoderOffset = 0.1 * M_PI / 180.0;  // rad: an absolute encoder's integral accuracy
  for (double& o : v.motor_encoder_offset) o = Uniform(&rng, -kEncoderOffset, kEncoderOffset);
  for (double& o : v.joint_encoder_offset) o = Uniform(&rng, -kEncoderOffset, kEncoderOffset);
  v.transport_delay_s = Uniform(&rng, 0.0, 0.002);
  return v;
}

}  // namespace csb
