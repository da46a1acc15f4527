# Tests of the estimator (ctest names estimator.*) and its benchmark (bench_estimator, not run by ctest).
add_executable(test_estimator
  test_board_estimator.cc
  test_board_estimator_mujoco.cc
  test_pelvis_ekf.cc
  test_state_estimator.cc
  test_health_monitor.cc
  test_estimator_config.cc
  test_lcm_adapters.cc
  test_input_check.cc
  test_frozen_imu_detector.cc
)
target_link_libraries(test_estimator PRIVATE csb_estimator csb_estimator_lcm csb_mujoco GTest::gtest_main)
target_compile_definitions(test_estimator PRIVATE
  CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}"
  CSB_SNAKEBOARD_XML="${CSB_MODEL_DIR}/scene_board.xml"
  CSB_RIDING_SCENE_XML="${CSB_MODEL_DIR}/scene_flat.xml")
gtest_discover_tests(test_estimator TEST_PREFIX estimator. DISCOVERY_TIMEOUT 30)

# The --from-truth relay over LCM, in a private network namespace.
add_executable(test_truth_relay_loop test_truth_relay_loop.cc)
target_link_libraries(test_truth_relay_loop PRIVATE csb_estimator_lcm GTest::gtest_main)
target_compile_definitions(test_truth_relay_loop PRIVATE CSB_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/tests/fuzz/corpus")
add_test(NAME estimator.TruthRelayLoop.TruthWithImpossibleCountsIsCountedAndTheNextOneRelayed
         COMMAND ${CSB_NETNS} $<TARGET_FILE:test_truth_relay_loop>)
set_tests_properties(estimator.TruthRelayLoop.TruthWithImpossibleCountsIsCountedAndTheNextOneRelayed
                     PROPERTIES TIMEOUT 60)

# Integration test: the real sim_bridge, estimator and controller processes over LCM in a private network namespace,
# the balance controller closing the loop on the estimate (about 30 s of wall time).
if(TARGET sim_bridge AND TARGET estimator AND TARGET controller AND TARGET csb_process)
  add_executable(test_estimator_process test_estimator_process.cc)
  target_link_libraries(test_estimator_process PRIVATE csb_process csb_lcm_util csb_lcmtypes csb_common
                        GTest::gtest_main)
  target_compile_definitions(test_estimator_process PRIVATE
    CSB_SIM_BRIDGE_BIN="$<TARGET_FILE:sim_bridge>" CSB_ESTIMATOR_BIN="$<TARGET_FILE:estimator>"
    CSB_CONTROLLER_BIN="$<TARGET_FILE:controller>" CSB_TEST_TIME_SCALE=${CSB_TEST_TIME_SCALE})
  add_dependencies(test_estimator_process sim_bridge estimator controller)
  foreach(case EstimatesTrackGroundTruthWhileTheControllerBalances FromTruthWithoutSimulatorRefusesToStart)
    add_test(NAME estimator.process.${case}
             COMMAND ${CSB_NETNS} $<TARGET_FILE:test_estimator_process> --gtest_filter=EstimatorProcess.${case})
    math(EXPR timeout "180 * ${CSB_TEST_TIME_SCALE}")
    set_tests_properties(estimator.process.${case} PROPERTIES TIMEOUT ${timeout})
  endforeach()
endif()

if(TARGET csb_estimator_cassie)
  add_executable(bench_estimator bench_estimator.cc)
  target_link_libraries(bench_estimator PRIVATE csb_estimator_cassie benchmark::benchmark)
  target_compile_definitions(bench_estimator PRIVATE CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}")
endif()

# The per-sample path does not allocate: its own executable because it replaces the global allocator. Not in
# sanitizer builds, where the sanitizers own the allocator.
if(TARGET csb_estimator_cassie AND NOT CSB_SANITIZE)
  add_executable(test_estimator_no_allocation test_estimator_no_allocation.cc)
  target_include_directories(test_estimator_no_allocation PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_link_libraries(test_estimator_no_allocation PRIVATE csb_estimator_cassie csb_estimator_lcm GTest::gtest_main)
  target_compile_definitions(test_estimator_no_allocation PRIVATE CSB_ESTIMATOR_CONFIG_PATH="${CSB_ESTIMATOR_CONFIG}")
  gtest_discover_tests(test_estimator_no_allocation TEST_PREFIX estimator. DISCOVERY_TIMEOUT 30)
endif()
