# Tests of the operator process (operator.*): the radio map and its config on their own, and the binary on LCM
# inside a private network namespace.
add_executable(test_operator_radio test_radio_map.cc test_radio_map_config.cc)
target_link_libraries(test_operator_radio PRIVATE csb_operator_radio GTest::gtest_main)
target_compile_definitions(test_operator_radio PRIVATE CSB_OPERATOR_CONFIG_FILE="${CSB_OPERATOR_CONFIG}")
gtest_discover_tests(test_operator_radio TEST_PREFIX "operator." DISCOVERY_TIMEOUT 30)

add_executable(test_operator_process test_operator_process.cc)
target_link_libraries(test_operator_process PRIVATE csb_process csb_common csb_lcmtypes lcm::lcm GTest::gtest_main)
target_compile_definitions(test_operator_process PRIVATE OPERATOR_BINARY="$<TARGET_FILE:operator>")
add_dependencies(test_operator_process operator)
set_target_properties(test_operator_process PROPERTIES CROSSCOMPILING_EMULATOR ${CSB_NETNS})
gtest_discover_tests(test_operator_process TEST_PREFIX "operator." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

# The teleop: its keys and status line on their own, and the binary in a tmux terminal on LCM.
add_executable(test_teleop test_teleop_keys.cc)
target_link_libraries(test_teleop PRIVATE csb_teleop GTest::gtest_main)
gtest_discover_tests(test_teleop TEST_PREFIX "operator." DISCOVERY_TIMEOUT 30)

add_executable(test_teleop_tmux test_teleop_tmux.cc)
target_link_libraries(test_teleop_tmux PRIVATE csb_common csb_lcmtypes lcm::lcm GTest::gtest_main Threads::Threads)
target_compile_definitions(test_teleop_tmux PRIVATE TELEOP_BINARY="$<TARGET_FILE:teleop>")
add_dependencies(test_teleop_tmux teleop)
set_target_properties(test_teleop_tmux PROPERTIES CROSSCOMPILING_EMULATOR ${CSB_NETNS})
gtest_discover_tests(test_teleop_tmux TEST_PREFIX "operator." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

# The launcher's plan and heartbeat watch.
add_executable(test_launch_plan test_launch_plan.cc)
target_link_libraries(test_launch_plan PRIVATE csb_launch_lib GTest::gtest_main)
gtest_discover_tests(test_launch_plan TEST_PREFIX "operator." DISCOVERY_TIMEOUT 30)

# The first ride, end to end: tools/launch sim, the teleop in tmux, Ctrl-C. About 30 s of wall time at the 2 kHz
# wall clock, under SCHED_FIFO where allowed (as the stack runs on the robot's computer), alone.
if(TARGET sim_bridge AND TARGET controller AND TARGET estimator)
  add_executable(test_launch_sim_ride test_launch_sim_ride.cc)
  target_link_libraries(test_launch_sim_ride PRIVATE csb_process csb_common csb_lcmtypes lcm::lcm GTest::gtest_main
                        Threads::Threads)
  target_compile_definitions(test_launch_sim_ride PRIVATE TELEOP_BINARY="$<TARGET_FILE:teleop>"
                             LAUNCH_SCRIPT="${PROJECT_SOURCE_DIR}/tools/launch" CSB_BUILD_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(test_launch_sim_ride teleop csb_launch)
  add_test(NAME operator.LaunchSimRide.TeleopKeysRideTheBoardThenCtrlCStopsTheStackInReverseOrderFromDamping
           COMMAND ${CSB_NETNS} ${PROJECT_SOURCE_DIR}/tests/run_realtime.sh $<TARGET_FILE:test_launch_sim_ride>)
  set_tests_properties(operator.LaunchSimRide.TeleopKeysRideTheBoardThenCtrlCStopsTheStackInReverseOrderFromDamping
                       PROPERTIES TIMEOUT 150 RUN_SERIAL TRUE LABELS wallclock SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()

# cmake --install into build/test-install: every binary and config of the user PC, and the installed launcher
# resolving all of them inside the prefix.
add_test(NAME operator.InstallHasTheUserPcsFilesAndTheInstalledLaunchUsesThem
         COMMAND ${CSB_NETNS} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(operator.InstallHasTheUserPcsFilesAndTheInstalledLaunchUsesThem PROPERTIES TIMEOUT 60)
