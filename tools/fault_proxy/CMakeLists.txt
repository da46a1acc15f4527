# fault_proxy: an LCM relay that injects faults between two processes of the stack (tests/reliability).
add_library(csb_fault_proxy fault_plan.cc imu_faults.cc lockstep_answers.cc fault_proxy.cc)
target_include_directories(csb_fault_proxy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_fault_proxy PUBLIC csb_lcm_util csb_lcmtypes lcm::lcm)

add_executable(fault_proxy main.cc)
target_link_libraries(fault_proxy PRIVATE csb_fault_proxy CLI11::CLI11)
install(TARGETS fault_proxy RUNTIME DESTINATION bin)
