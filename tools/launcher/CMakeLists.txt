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
  CSB_LAUNCH_OPERATOR="$<TARGET_FILE:operator>" CSB_LAUNCH_LCM_RECORD="$<TARGET_FILE:lcm_record>")
add_dependencies(csb_launch sim_bridge hw_bridge estimator controller operator lcm_record)

# The robot's user PC: every process of both setups, the tools that drive and inspect them, their configs, the
# models and lcm-spy with the stack's Java types. <prefix>/bin/csb_launch finds them beside itself.
install(TARGETS csb_launch sim_bridge hw_bridge estimator controller operator teleop cassie_packet
        RUNTIME DESTINATION bin)
if(TARGET mission)
  install(TARGETS mission RUNTIME DESTINATION bin)
endif()
# The controller's config names its URDF relative to itself (../../models from controller/config/ in the source
# tree); installed, every config sits in share/cassie_snakeboard/config beside models/.
set(csb_controller_yaml ${PROJECT_SOURCE_DIR}/controller/config/controller.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${csb_controller_yaml})
file(READ ${csb_controller_yaml} csb_source_yaml)
string(REPLACE "urdf_path: ../../models/" "urdf_path: ../models/" csb_installed_yaml "${csb_source_yaml}")
if(csb_installed_yaml STREQUAL csb_source_yaml)
  message(FATAL_ERROR "controller.yaml's urdf_path is not ../../models/...: the installed config would not find it")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/controller.yaml.new "${csb_installed_yaml}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/controller.yaml.new ${CMAKE_CURRENT_BINARY_DIR}/installed/controller.yaml
               COPYONLY)
install(FILES
  ${PROJECT_SOURCE_DIR}/hw_bridge/config/hw_bridge.yaml
  ${PROJECT_SOURCE_DIR}/hw_bridge/config/user_pc.nft
  ${PROJECT_SOURCE_DIR}/estimator/config/estimator.yaml
  ${CMAKE_CURRENT_BINARY_DIR}/installed/controller.yaml
  ${PROJECT_SOURCE_DIR}/tools/operator/config/operator.yaml
  ${PROJECT_SOURCE_DIR}/sim_bridge/config/sim_bridge.yaml
  DESTINATION share/cassie_snakeboard/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION share/cassie_snakeboard/models)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/lcm-spy ${PROJECT_SOURCE_DIR}/tools/launch
        DESTINATION share/cassie_snakeboard/tools)
if(CSB_LCM_JAR)
  install(FILES ${CSB_LCM_JAR} DESTINATION share/cassie_snakeboard/lcmtypes)
endif()
