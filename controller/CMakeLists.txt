add_subdirectory(qp)

# The balance law, safety and the LCM node; the controller's main only wires them.
add_library(csb_controller src/controller_config.cc src/balance_controller.cc src/safety_monitor.cc
            src/ride_planner.cc src/gait_sway.cc src/cycle_average.cc src/operator_command_gate.cc
            src/controller_node.cc src/path_follower.cc src/sample_pairing.cc src/state_predictor.cc
            src/lcm_adapters.cc src/held_operator_commands.cc)
target_include_directories(csb_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_controller PUBLIC csb_cassie_model csb_qp csb_snakeboard csb_path_planning csb_lcm_util csb_lcmtypes
                      PRIVATE csb_snakeboard_yaml csb_yaml_file)

add_executable(controller main.cc)
target_compile_definitions(controller PRIVATE
                           CSB_CONTROLLER_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/controller.yaml")
target_link_libraries(controller PRIVATE csb_controller CLI11::CLI11)
install(TARGETS controller RUNTIME DESTINATION bin)
