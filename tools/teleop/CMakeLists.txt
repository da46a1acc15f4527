# teleop: the stack driven from a terminal (library csb_teleop: keys and status line; process teleop).
add_library(csb_teleop teleop_keys.cc status_line.cc)
target_include_directories(csb_teleop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_teleop PUBLIC csb_common csb_lcmtypes)

add_executable(teleop main.cc)
target_link_libraries(teleop PRIVATE csb_teleop csb_lcm_util lcm::lcm CLI11::CLI11)
