# hw_bridge: the robot's UDP protocol, the board's CAN protocol, the safety supervisor (library csb_hw_bridge),
# the hw_bridge process and the cassie_packet tool.
add_library(csb_hw_bridge
  src/cassie_out.cc
  src/cassie_user_in.cc
  src/robot_output_conversion.cc
  src/sequence_header.cc
  src/udp_transport.cc
  src/board_can_protocol.cc
  src/can_transport.cc
  src/supervisor_config.cc
  src/safety_supervisor.cc
  src/answer_latency.cc
  src/status_report.cc
  src/bridge_cycle.cc
  src/hw_bridge.cc
  src/packet_json.cc)
target_include_directories(csb_hw_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_hw_bridge PUBLIC csb_common csb_lcm_util csb_lcmtypes lcm::lcm PRIVATE csb_yaml_file)

set(CSB_HW_BRIDGE_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/config/hw_bridge.yaml CACHE INTERNAL "hw_bridge supervisor config")

add_executable(hw_bridge main.cc)
target_link_libraries(hw_bridge PRIVATE csb_hw_bridge CLI11::CLI11)
target_compile_definitions(hw_bridge PRIVATE CSB_HW_BRIDGE_DEFAULT_CONFIG="${CSB_HW_BRIDGE_CONFIG}")

add_executable(cassie_packet cassie_packet_main.cc)
target_link_libraries(cassie_packet PRIVATE csb_hw_bridge CLI11::CLI11)

add_subdirectory(emulator)
