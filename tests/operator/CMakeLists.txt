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
