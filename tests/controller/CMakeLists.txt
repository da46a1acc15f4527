# Tests of the balance QP solver (ctest names qp.*) and its benchmark bench_qp (not run by ctest).
add_library(csb_qp_test_support STATIC balance_qp_instances.cc kkt_check.cc)
target_include_directories(csb_qp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csb_qp_test_support PUBLIC csb_qp)

add_executable(bench_qp bench_qp.cc)
target_link_libraries(bench_qp PRIVATE csb_qp_test_support benchmark::benchmark)

foreach(name active_set_qp balance_qp_builder grasp_map qp_status)
  csb_add_gtest(qp_${name}_test SOURCES test_${name}.cc LIBS csb_qp_test_support PREFIX qp.)
endforeach()
# Its own executable: it replaces the global allocation functions to count them. Not in sanitizer builds, which
# own the allocator.
if(NOT CSB_SANITIZE)
  csb_add_gtest(qp_allocation_test SOURCES test_qp_allocation.cc LIBS csb_qp_test_support PREFIX qp.)
endif()
csb_add_gtest(qp_balance_qp_reference_test SOURCES test_balance_qp_reference.cc
              LIBS csb_qp_test_support Ceres::ceres PREFIX qp.)

set(controller_config_defines CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml")

# Tests of the controller's config loader, safety monitor, operator command checks (controller.*) and of its LCM
# loop (controller.node.*, in a private network namespace).
csb_add_gtest(test_controller
  SOURCES test_controller_config.cc test_safety_monitor.cc test_operator_command_gate.cc test_sample_pairing.cc
          test_state_predictor.cc test_lcm_adapters.cc
  LIBS csb_controller yaml-cpp DEFINES ${controller_config_defines} CSB_MODEL_DIR="${CSB_MODEL_DIR}"
  PREFIX controller.)

csb_add_gtest(test_controller_node SOURCES test_controller_node.cc LIBS csb_controller
  DEFINES ${controller_config_defines} CSB_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/tests/fuzz/corpus"
  NETNS PREFIX controller.node. FILTER_PREFIX ControllerNodeTest. PROPERTIES TIMEOUT 60
  CASES OperatorCommandsWithImpossibleCountsAreCountedNotDecoded MalformedStaleAndReorderedOperatorCommandsAreCounted
        CommandsDoNotDependOnWhetherTheBoardStateCameFirst StaleStateIsAnsweredWithDampingCommands
        ASampleIsTickedOnceHoweverOftenItComes ThePredictionHorizonFollowsTheMeasuredTransportDelay)

# The riding gaits and outer loops (controller.ride.*), with the shipped settings.
csb_add_gtest(test_ride_planner SOURCES test_ride_planner.cc test_cycle_average.cc test_gait_sway.cc
                                    test_fitted_snakeboard_parameters.cc
  LIBS csb_controller DEFINES ${controller_config_defines} PREFIX controller.ride.)

# Operator commands held until the message time they carry.
csb_add_gtest(test_held_operator_commands SOURCES test_held_operator_commands.cc LIBS csb_controller
  PREFIX controller.)
