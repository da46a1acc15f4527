# The MuJoCo scene of Cassie on the snakeboard, as sim_bridge, robot_emulator and the tests use it.

# The start pose: Cassie standing on the board's pads, solved with Ceres.
add_library(csb_initial_pose src/initial_pose.cc)
target_include_directories(csb_initial_pose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_initial_pose PUBLIC mujoco::mujoco csb_common csb_mujoco PRIVATE Ceres::ceres)

# The scene: joints, actuators and sensors found by name, stepped and read out; its wheels' rolling resistance and
# its model variations.
add_library(csb_cassie_board_sim src/cassie_board_sim.cc src/model_variation.cc src/model_variation_file.cc
            src/wheel_rolling_resistance.cc src/foot_bindings.cc)
target_include_directories(csb_cassie_board_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_cassie_board_sim PUBLIC csb_common csb_lcmtypes csb_mujoco mujoco::mujoco
                      PRIVATE csb_initial_pose csb_yaml_file)
