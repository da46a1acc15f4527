// The MuJoCo board alone (scene_board.xml) carrying Cassie's weight on its pads, with the contact options of the
// scene Cassie rides it on: the wheels sink into the ground as far as when ridden, which sets their rolling radius.
#pragma once

#include <mujoco/mujoco.h>

#include <csb/mujoco/mujoco_handles.h>

#include <string>

namespace csb::estimator::test_support {

inline MjModelPtr LoadLoadedBoard(const std::string& board_scene, const std::string& riding_scene,
                                  std::string* error) {
  const MjModelPtr riding = LoadMjModel(riding_scene, error);
  if (!riding) return nullptr;
  const int pelvis = mj_name2id(riding.get(), mjOBJ_BODY, "pelvis");
  MjModelPtr m = LoadMjModel(board_scene, error);
  if (!m || pelvis < 0) {
    if (pelvis < 0) *error = riding_scene + ": no body pelvis";
    return nullptr;
  }
  m->opt.noslip_iterations = riding->opt.noslip_iterations;
  const double half_cassie = 0.5 * riding->body_subtreemass[pelvis];
  for (const char* pad : {"pad_back", "pad_front"}) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, pad);
    const double scale = (m->body_mass[b] + half_cassie) / m->body_mass[b];
    m->body_mass[b] *= scale;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= scale;
  }
  return m;
}

}  // namespace csb::estimator::test_support
