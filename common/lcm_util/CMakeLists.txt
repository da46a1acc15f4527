add_library(csb_lcm_util src/lcm.cc src/status_publisher.cc src/lcm_handle.cc src/checked_subscription.cc
            src/latency_histogram.cc src/log_recorder.cc)
target_include_directories(csb_lcm_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_lcm_util PUBLIC csb_common csb_lcmtypes lcm::lcm)
