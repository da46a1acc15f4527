// A realistic controller input for benchmarks and the allocation test: Cassie standing on the board as placed by
// the simulator, converted as `estimator --from-truth` and the controller node convert it, and the controller built
// from its shipped config.
#pragma once

#include <memory>
#include <string>

#include <csb/board_state_t.hpp>
#include <csb/cassie_model/cassie_model.h>
#include <csb/controller/balance_controller.h>
#include <csb/controller/controller_config.h>
#include <csb/controller/lcm_adapters.h>
#include <csb/estimator/lcm_adapters.h>
#include <csb/ground_truth_t.hpp>
#include <csb/robot_state_t.hpp>

#include "csb/cassie_board_sim/cassie_board_sim.h"

namespace csb::testing {

struct ControllerFixture {
  controller::ControllerConfig config;
  std::unique_ptr<cassie_model::CassieModel> model;
  controller::BalanceState state;
  controller::BoardState board;

  // Returns an empty string on success, else the error.
  std::string Load() {
    config = controller::LoadControllerConfig(CSB_CONTROLLER_CONFIG);
    model = std::make_unique<cassie_model::CassieModel>(cassie_model::CassieModel::FromUrdfFile(config.urdf_path));
    std::string error;
    auto sim = CassieBoardSim::Load(std::string(CSB_MODEL_DIR) + "/scene_flat.xml", &error);
    if (!sim || !sim->ResetToStandingPose(&error)) return error;
    ground_truth_t truth;
    sim->ReadGroundTruth(&truth);
    robot_state_t robot{};
    board_state_t board_msg{};
    if (!estimator::TruthToStates(truth, &robot, &board_msg)) return "malformed ground truth";
    controller::FromMessage(robot, &state);
    controller::FromMessage(board_msg, &board);
    state.psi = board.psi;
    state.psi_rate = board.psid;
    return "";
  }
};

}  // namespace csb::testing
