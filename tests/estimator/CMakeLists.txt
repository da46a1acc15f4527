# Tests of the estimator (ctest names estimator.*) and its benchmark (bench_estimator, not run by ctest).
csb_add_gtest(test_estimator
  SOURCES test_board_estimator.cc test_board_estimator_mujoco.cc test_pelvis_ekf.cc test_state_estimator.cc
          test_health_monitor.cc test_estimator_config.cc test_lcm_adapters.cc test_input_check.cc
          test_frozen_imu_detector.cc
  LIBS csb_estimator csb_estimator_lcm csb_mujoco
  DEFINES CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}" CSB_SNAKEBOARD_XML="${CSB_MODEL_DIR}/scene_board.xml"
          CSB_RIDING_SCENE_XML="${CSB_MODEL_DIR}/scene_flat.xml"
  PREFIX estimator.)

# The --from-truth relay over LCM, in a private network namespace.
csb_add_gtest(test_truth_relay_loop SOURCES test_truth_relay_loop.cc LIBS csb_estimator_lcm
  DEFINES CSB_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/tests/fuzz/corpus"
  NETNS NAME estimator.TruthRelayLoop.TruthWithImpossibleCountsIsCountedAndTheNextOneRelayed PROPERTIES TIMEOUT 60)

# Integration test: the real sim_bridge, estimator and controller processes over LCM in a private network namespace,
# the balance controller closing the loop on the estimate (about 30 s of wall time).
math(EXPR timeout "180 * ${CSB_TEST_TIME_SCALE}")
csb_add_gtest(test_estimator_process SOURCES test_estimator_process.cc
  LIBS csb_process csb_lcm_util csb_lcmtypes csb_common
  DEFINES CSB_SIM_BRIDGE_BIN="$<TARGET_FILE:sim_bridge>" CSB_ESTIMATOR_BIN="$<TARGET_FILE:estimator>"
          CSB_CONTROLLER_BIN="$<TARGET_FILE:controller>" CSB_TEST_TIME_SCALE=${CSB_TEST_TIME_SCALE}
  DEPENDS sim_bridge estimator controller
  NETNS PREFIX estimator.process. FILTER_PREFIX EstimatorProcess. PROPERTIES TIMEOUT ${timeout}
  CASES EstimatesTrackGroundTruthWhileTheControllerBalances FromTruthWithoutSimulatorRefusesToStart)

add_executable(bench_estimator bench_estimator.cc)
target_link_libraries(bench_estimator PRIVATE csb_estimator_cassie benchmark::benchmark)
target_compile_definitions(bench_estimator PRIVATE CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}")

# The per-sample path does not allocate: its own executable because it replaces the global allocator. Not in
# sanitizer builds, where the sanitizers own the allocator.
if(NOT CSB_SANITIZE)
  csb_add_gtest(test_estimator_no_allocation SOURCES test_estimator_no_allocation.cc
    LIBS csb_estimator_cassie csb_estimator_lcm INCLUDES ${CMAKE_SOURCE_DIR}/tests/support
    DEFINES CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}" PREFIX estimator.)
endif()

# The pairing of a simulator's board samples with the robot samples of the same seq (SamplePipeline, board_every).
csb_add_gtest(test_sample_pipeline SOURCES test_sample_pipeline.cc LIBS csb_estimator_cassie csb_estimator_lcm
  DEFINES CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}" PREFIX estimator.)
