# csb_launch: one setup of the stack (robot or sim) started in order, watched and stopped (tools/launch runs it).
# Also the install manifest of the robot's user PC: every binary and config `csb_launch robot` (and sim) needs.
add_library(csb_launch_lib launch_plan.cc heartbeat_watch.cc stack_launcher.cc)
target_include_directories(csb_launch_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_launch_lib PUBLIC csb_process csb_lcm_util csb_common csb_lcmtypes lcm::lcm)

add_executable(csb_launch main.cc)
target_link_libraries(csb_launch PRIVATE csb_launch_lib CLI11::CLI11)
target_compile_definitions(csb_launch PRIVATE
  CSB_LAUNCH_SOURCE="${PROJECT_SOURCE_DIR}"
  CSB_LAUNCH_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>" CSB_LAUNCH_HW_BRIDGE="$<TARGET_FILE:hw_bridge>"
  CSB_LAUNCH_ESTIMATOR="$<TARGET_FILE:estimator>" CSB_LAUNCH_CONTROLLER="$<TARGET_FILE:controller>"
  CSB_LAUNCH_OPERATOR="$<TARGET_FILE:operator>")
add_dependencies(csb_launch sim_bridge hw_bridge estimator controller operator)

install(TARGETS csb_launch operator teleop hw_bridge cassie_packet estimator RUNTIME DESTINATION bin)
install(FILES
  ${PROJECT_SOURCE_DIR}/hw_bridge/config/hw_bridge.yaml
  ${PROJECT_SOURCE_DIR}/hw_bridge/config/user_pc.nft
  ${PROJECT_SOURCE_DIR}/estimator/config/estimator.yaml
  ${PROJECT_SOURCE_DIR}/controller/config/controller.yaml
  ${PROJECT_SOURCE_DIR}/tools/operator/config/operator.yaml
  ${PROJECT_SOURCE_DIR}/sim_bridge/config/sim_bridge.yaml
  DESTINATION share/cassie_snakeboard/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION share/cassie_snakeboard/models)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/lcm-spy DESTINATION share/cassie_snakeboard/tools)
