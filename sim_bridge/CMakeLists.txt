add_subdirectory(cassie_board_sim)

# The simulation's loops, sensors and config; sim_bridge's main only wires them.
add_library(csb_sim_bridge sensor_model.cc sim_config.cc sim_loop.cc scene_builder.cc state_snapshot.cc)
target_include_directories(csb_sim_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_sim_bridge PUBLIC csb_cassie_board_sim csb_lcm_util csb_lcmtypes csb_mujoco mujoco::mujoco
                      PRIVATE csb_yaml_file)

# The live viewer (--viewer): MuJoCo's rendering in a GLFW window, fed by the loop's StateSnapshot.
add_library(csb_sim_viewer viewer.cc)
target_include_directories(csb_sim_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_sim_viewer PUBLIC csb_sim_bridge csb_mujoco mujoco::mujoco csb_common
                      PRIVATE glfw Threads::Threads)

add_executable(sim_bridge main.cc)
target_compile_definitions(sim_bridge PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}"
                           CSB_SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/sim_bridge.yaml")
target_link_libraries(sim_bridge PRIVATE csb_sim_bridge csb_sim_viewer CLI11::CLI11)
install(TARGETS sim_bridge RUNTIME DESTINATION bin)
