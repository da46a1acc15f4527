# Tests of the operator process (operator.*): the radio map and its config on their own, and the binary on LCM
# inside a private network namespace.
csb_add_gtest(test_operator_radio SOURCES test_radio_map.cc test_radio_map_config.cc LIBS csb_operator_radio
  DEFINES CSB_OPERATOR_CONFIG_FILE="${CSB_OPERATOR_CONFIG}" PREFIX operator.)
csb_add_gtest(test_operator_process SOURCES test_operator_process.cc
  LIBS csb_process csb_common csb_lcmtypes lcm::lcm DEFINES OPERATOR_BINARY="$<TARGET_FILE:operator>"
  DEPENDS operator NETNS PREFIX operator. PROPERTIES TIMEOUT 60)

# The teleop: its keys and status line on their own, and the binary in a tmux terminal on LCM.
csb_add_gtest(test_teleop SOURCES test_teleop_keys.cc LIBS csb_teleop PREFIX operator.)
csb_add_gtest(test_teleop_tmux SOURCES test_teleop_tmux.cc LIBS csb_common csb_lcmtypes lcm::lcm Threads::Threads
  DEFINES TELEOP_BINARY="$<TARGET_FILE:teleop>" DEPENDS teleop NETNS PREFIX operator. PROPERTIES TIMEOUT 60)

# The launcher's plan and heartbeat watch.
csb_add_gtest(test_launch_plan SOURCES test_launch_plan.cc LIBS csb_launch_lib PREFIX operator.)
