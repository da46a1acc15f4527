# Tests of the operator process (operator.*): the radio map and its config on their own, and the binary on LCM
# inside a private network namespace.
csb_add_gtest(test_operator_radio SOURCES test_radio_map.cc test_radio_map_config.cc LIBS csb_operator_radio csb_controller
  DEFINES CSB_OPERATOR_CONFIG_FILE="${CSB_OPERATOR_CONFIG}" PREFIX operator.)
csb_add_gtest(test_operator_process SOURCES test_operator_process.cc
  LIBS csb_process csb_common csb_lcmtypes csb_lcm_util lcm::lcm DEFINES OPERATOR_BINARY="$<TARGET_FILE:operator>"
  DEPENDS operator NETNS PREFIX operator. PROPERTIES TIMEOUT 60)

# The teleop: its keys and status line on their own, and the binary in a tmux terminal on LCM.
csb_add_gtest(test_teleop SOURCES test_teleop_keys.cc LIBS csb_teleop csb_controller PREFIX operator.)
csb_add_gtest(test_teleop_tmux SOURCES test_teleop_tmux.cc LIBS csb_common csb_lcmtypes csb_lcm_util lcm::lcm Threads::Threads
  DEFINES TELEOP_BINARY="$<TARGET_FILE:teleop>" DEPENDS teleop NETNS PREFIX operator. PROPERTIES TIMEOUT 60)

# The launcher's plan and heartbeat watch.
csb_add_gtest(test_launch_plan SOURCES test_launch_plan.cc LIBS csb_launch_lib PREFIX operator.)

# The first ride, end to end: tools/launch sim, the teleop in tmux, Ctrl-C. About 30 s of wall time at the 2 kHz
# wall clock, under SCHED_FIFO where allowed (as the stack runs on the robot's computer), alone.
csb_add_gtest(test_launch_sim_ride SOURCES test_launch_sim_ride.cc
  LIBS csb_process csb_common csb_lcmtypes csb_lcm_util lcm::lcm Threads::Threads
  DEFINES TELEOP_BINARY="$<TARGET_FILE:teleop>" LAUNCH_SCRIPT="${PROJECT_SOURCE_DIR}/tools/launch"
          CSB_BUILD_DIR="${PROJECT_BINARY_DIR}"
  DEPENDS teleop csb_launch sim_bridge controller estimator NETNS RUNNER ${PROJECT_SOURCE_DIR}/tests/run_realtime.sh
  NAME operator.LaunchSimRide.TeleopKeysRideTheBoardThenCtrlCStopsTheStackInReverseOrderFromDamping
  PROPERTIES TIMEOUT 150 RUN_SERIAL TRUE LABELS wallclock SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# cmake --install into build/test-install: every binary and config of the user PC, and the installed launcher
# resolving all of them inside the prefix.
add_test(NAME operator.InstallHasTheUserPcsFilesAndTheInstalledLaunchUsesThem
         COMMAND ${CSB_NETNS} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(operator.InstallHasTheUserPcsFilesAndTheInstalledLaunchUsesThem PROPERTIES TIMEOUT 60)
