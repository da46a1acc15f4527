# robot_emulator: the MuJoCo scene of sim_bridge behind the robot's UDP protocol and the board's CAN frames, for
# hardware-in-the-loop tests of hw_bridge and the stack (library csb_robot_emulator, process robot_emulator).
add_library(csb_robot_emulator
  src/drive_model.cc
  src/robot_input_gate.cc
  src/board_frame_sink.cc
  src/robot_state_packet.cc
  src/radio_schedule.cc
  src/emulator_trace.cc
  src/robot_emulator.cc
  src/emulator_summary.cc)
target_include_directories(csb_robot_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_robot_emulator PUBLIC csb_hw_bridge csb_sim_bridge csb_common)

add_executable(robot_emulator main.cc)
target_link_libraries(robot_emulator PRIVATE csb_robot_emulator CLI11::CLI11)
target_compile_definitions(robot_emulator PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}"
                           CSB_SIM_CONFIG="${PROJECT_SOURCE_DIR}/sim_bridge/config/sim_bridge.yaml")
