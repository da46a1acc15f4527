// A realistic controller input for benchmarks and the allocation test: Cassie standing on the board as placed by
// the simulator, in the controller's reduced coordinates, and the controller built from its shipped config.
#pragma once

#include <memory>
#include <string>

#include <csb/board_state_t.hpp>
#include <csb/cassie_model/cassie_model.h>
#include <csb/controller/balance_controller.h>
#include <csb/controller/controller_config.h>
#include <csb/ground_truth_t.hpp>

#include "csb/cassie_board_sim/cassie_board_sim.h"

namespace csb::testing {

struct ControllerFixture {
  controller::ControllerConfig config;
  std::unique_ptr<cassie_model::CassieModel> model;
  controller::BalanceState state;
  board_state_t board{};

  // Returns an empty string on success, else the error.
  std::string Load() {
    config = controller::LoadControllerConfig(CSB_CONTROLLER_CONFIG);
    model = std::make_unique<cassie_model::CassieModel>(cassie_model::CassieModel::FromUrdfFile(config.urdf_path));
    std::string error;
    auto sim = CassieBoardSim::Load(std::string(CSB_MODEL_DIR) + "/scene_flat.xml", &error);
    if (!sim || !sim->ResetToStandingPose(&error)) return error;
    ground_truth_t t;
    sim->ReadGroundTruth(&t);
    for (int i = 0; i < 3; ++i) {
      state.q[i] = t.pelvis_position[i];
      state.v[i] = t.pelvis_velocity[i];
      state.v[3 + i] = t.pelvis_angular_velocity[i];
    }
    for (int i = 0; i < 4; ++i) state.q[3 + i] = t.pelvis_orientation[i];
    for (int j = 0; j < kNumLegJoints; ++j) {
      state.q[7 + j] = t.joint_position[j];
      state.v[6 + j] = t.joint_velocity[j];
    }
    board.theta = t.board_planar[2];
    return "";
  }
};

}  // namespace csb::testing
