// The operator process's loop: robot_output_t (the radio) and board_state_t (the pose to ride on from) in,
// operator_command_t out at the configured rate, through RadioMap; STATUS_operator says whether the radio is obeyed
// and why not. A command is stamped with the newest robot sample's time, the clock the controller judges it by.
#pragma once

#include <csignal>
#include <cstdint>
#include <optional>

#include <lcm/lcm-cpp.hpp>

#include <csb/board_state_t.hpp>
#include <csb/robot_output_t.hpp>

#include "csb/lcm_util/status_publisher.h"
#include "csb/sample_clock.h"
#include "radio_map.h"

namespace csb::operator_radio {

class OperatorNode {
 public:
  OperatorNode(lcm::LCM* lcm, const RadioMapConfig& config);

  // Publishes until *stop, then one last stand command and a final status. Returns 0, or 3 on an LCM error.
  int Run(const volatile std::sig_atomic_t* stop);

  // One publishing tick at monotonic time now_us (Run's body; tests call it directly).
  void Tick(int64_t now_us);

 private:
  void OnRobotOutput(const lcm::ReceiveBuffer*, const std::string&, const robot_output_t* msg);
  void OnBoardState(const lcm::ReceiveBuffer*, const std::string&, const board_state_t* msg);
  void Publish(const operator_command_t& command);
  void ShowState(const operator_command_t& command, int64_t now_us);

  lcm::LCM* lcm_;
  RadioMapConfig config_;
  RadioMap map_;
  StatusPublisher status_;
  int published_ = 0, mode_counter_ = 0, speed_counter_ = 0, signal_losses_ = 0, non_finite_ = 0, silences_ = 0,
      refused_ = 0;

  RadioReading reading_;
  SampleClock robot_clock_;  // the robot's, which the controller judges a command by
  std::optional<BoardPose> board_;
  int64_t last_tick_us_ = -1;
};

}  // namespace csb::operator_radio
