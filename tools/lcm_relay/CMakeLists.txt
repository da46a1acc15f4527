# lcm_relay: one LCM network's messages republished on another (tools/lcm-spy: mpudpm -> udpm for Java).
add_library(csb_lcm_relay lcm_relay.cc)
target_include_directories(csb_lcm_relay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_lcm_relay PUBLIC lcm::lcm)

add_executable(lcm_relay main.cc)
target_link_libraries(lcm_relay PRIVATE csb_lcm_relay csb_lcm_util csb_common CLI11::CLI11)
install(TARGETS lcm_relay RUNTIME DESTINATION bin)
