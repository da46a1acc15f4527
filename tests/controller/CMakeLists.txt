# Tests of the balance QP solver (ctest names qp.*) and its benchmark bench_qp (not run by ctest).
add_library(csb_qp_test_support STATIC balance_qp_instances.cc kkt_check.cc)
target_include_directories(csb_qp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_qp_test_support PUBLIC csb_qp)

add_executable(qp_active_set_qp_test active_set_qp_test.cc)
target_link_libraries(qp_active_set_qp_test PRIVATE csb_qp_test_support GTest::gtest_main)
gtest_discover_tests(qp_active_set_qp_test TEST_PREFIX "qp.")

add_executable(bench_qp bench_qp.cc)
target_link_libraries(bench_qp PRIVATE csb_qp_test_support benchmark::benchmark)

# Its own executable: it replaces the global allocation functions to count them. Not in sanitizer builds, which
# own the allocator.
if(NOT CSB_SANITIZE)
  add_executable(qp_allocation_test qp_allocation_test.cc)
  target_link_libraries(qp_allocation_test PRIVATE csb_qp_test_support GTest::gtest_main)
  gtest_discover_tests(qp_allocation_test TEST_PREFIX "qp.")
endif()

add_executable(qp_balance_qp_reference_test balance_qp_reference_test.cc)
target_link_libraries(qp_balance_qp_reference_test PRIVATE csb_qp_test_support Ceres::ceres GTest::gtest_main)
gtest_discover_tests(qp_balance_qp_reference_test TEST_PREFIX "qp.")

foreach(name balance_qp_builder grasp_map qp_status)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.cc)
    add_executable(qp_${name}_test ${name}_test.cc)
    target_link_libraries(qp_${name}_test PRIVATE csb_qp_test_support GTest::gtest_main)
    gtest_discover_tests(qp_${name}_test TEST_PREFIX "qp.")
  endif()
endforeach()

# Tests of the controller's config loader, safety monitor, operator command checks (controller.*) and of its LCM
# loop (controller.node.*, in a private network namespace).
if(TARGET csb_controller)
  add_executable(test_controller controller_config_test.cc safety_monitor_test.cc operator_command_gate_test.cc
                 sample_pairing_test.cc state_predictor_test.cc lcm_adapters_test.cc)
  target_link_libraries(test_controller PRIVATE csb_controller yaml-cpp GTest::gtest_main)
  target_compile_definitions(test_controller PRIVATE
    CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml" CSB_MODEL_DIR="${CSB_MODEL_DIR}")
  gtest_discover_tests(test_controller TEST_PREFIX controller.)

  add_executable(test_controller_node controller_node_test.cc)
  target_link_libraries(test_controller_node PRIVATE csb_controller GTest::gtest_main)
  target_compile_definitions(test_controller_node PRIVATE
    CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml"
    CSB_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/tests/fuzz/corpus")
  foreach(case OperatorCommandsWithImpossibleCountsAreCountedNotDecoded
               MalformedStaleAndReorderedOperatorCommandsAreCounted
               CommandsDoNotDependOnWhetherTheBoardStateCameFirst StaleStateIsAnsweredWithDampingCommands
               ASampleIsTickedOnceHoweverOftenItComes)
    add_test(NAME controller.node.${case}
             COMMAND ${CSB_NETNS} $<TARGET_FILE:test_controller_node> --gtest_filter=ControllerNodeTest.${case})
    set_tests_properties(controller.node.${case} PROPERTIES TIMEOUT 60)
  endforeach()
endif()

# The riding gaits and outer loops (controller.ride.*), with the shipped settings.
if(TARGET csb_controller)
  add_executable(test_ride_planner ride_planner_test.cc cycle_average_test.cc fitted_snakeboard_parameters_test.cc)
  target_link_libraries(test_ride_planner PRIVATE csb_controller GTest::gtest_main)
  target_compile_definitions(test_ride_planner PRIVATE
    CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml")
  gtest_discover_tests(test_ride_planner TEST_PREFIX controller.ride.)
endif()
