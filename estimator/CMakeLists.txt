# The estimator: robot and board state from raw sensors. Library csb_estimator (transport-free filters),
# csb_estimator_lcm (LCM adapters and the process loop) and the `estimator` process.
add_library(csb_estimator
  src/estimator_config.cc
  src/angle_rate_filter.cc
  src/board_estimator.cc
  src/pelvis_ekf.cc
  src/contact_detector.cc
  src/input_check.cc
  src/health_monitor.cc
  src/frozen_imu_detector.cc
  src/state_estimator.cc
)
target_include_directories(csb_estimator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_estimator PUBLIC csb_common Eigen3::Eigen PRIVATE csb_yaml_file)
set(CSB_ESTIMATOR_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/config/estimator.yaml CACHE INTERNAL "default estimator config")

# Real leg kinematics, from the reduced Cassie model.
add_library(csb_estimator_cassie src/cassie_leg_kinematics.cc)
target_link_libraries(csb_estimator_cassie PUBLIC csb_estimator csb_cassie_model)

# LCM adapters and the process loops.
add_library(csb_estimator_lcm src/lcm_adapters.cc src/sample_pipeline.cc src/estimator_loop.cc src/truth_relay_loop.cc)
target_link_libraries(csb_estimator_lcm PUBLIC csb_estimator csb_lcm_util csb_lcmtypes lcm::lcm)

add_executable(estimator main.cc)
target_link_libraries(estimator PRIVATE csb_estimator_cassie csb_estimator_lcm CLI11::CLI11)
target_compile_definitions(estimator PRIVATE CSB_ESTIMATOR_CONFIG="${CSB_ESTIMATOR_CONFIG}")
