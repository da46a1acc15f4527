# operator: the robot's radio -> operator_command_t (library csb_operator_radio, process operator).
add_library(csb_operator_radio radio_map_config.cc radio_map.cc operator_node.cc)
target_include_directories(csb_operator_radio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_operator_radio PUBLIC csb_lcm_util csb_common csb_lcmtypes lcm::lcm PRIVATE csb_yaml_file)

set(CSB_OPERATOR_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/config/operator.yaml CACHE INTERNAL "operator radio map")
add_executable(operator main.cc)
target_link_libraries(operator PRIVATE csb_operator_radio CLI11::CLI11)
target_compile_definitions(operator PRIVATE CSB_OPERATOR_DEFAULT_CONFIG="${CSB_OPERATOR_CONFIG}")
