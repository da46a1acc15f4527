#include "csb/cassie_board_sim/model_variation.h"

#include <cmath>

#include "csb/cassie_board_sim/wheel_rolling_resistance.h"

namespace csb {
namespace {

bool InBoardSubtree(const mjModel* m, int body, int board) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == board) return true;
  return false;
}

// MuJoCo takes the larger friction of the two geoms in contact: both sides, pads and foot contacts, get the value.
bool SetPadFriction(double mu, mjModel* m, std::string* error) {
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
    if (!SetPadFriction(v.pad_friction, m, error)) return false;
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
  if (!std::isnan(v.slope)) {
    if (!std::isfinite(v.slope) || std::fabs(v.slope) > 0.2) {
      *error = "slope must be within +-0.2 rad";
      return false;
    }
    if (!TiltGround(v.slope, m, error)) return false;
  }
  return true;
}

}  // namespace csb
