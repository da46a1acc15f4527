# Paths in the ground plane: geometry and projection (the controller's path follower), corner rounding and the
# planner around circular obstacles (the scenario runner and tools/mission).
add_library(csb_path_planning src/path.cc src/ride_limits.cc src/corner_rounding.cc src/planner.cc)
target_include_directories(csb_path_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_path_planning PUBLIC csb_snakeboard csb_common)
