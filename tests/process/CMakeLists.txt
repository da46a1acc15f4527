csb_add_gtest(test_child_process SOURCES test_child_process.cc LIBS csb_process PREFIX process.)

# Every LCM process stops the same way on SIGINT and SIGTERM: exit 0 (a second or two each).
csb_add_gtest(test_stop_signals SOURCES test_stop_signals.cc LIBS csb_process csb_common csb_lcmtypes csb_lcm_util lcm::lcm
  DEFINES CSB_CONTROLLER_BIN="$<TARGET_FILE:controller>" CSB_ESTIMATOR_BIN="$<TARGET_FILE:estimator>"
          CSB_SIM_BRIDGE_BIN="$<TARGET_FILE:sim_bridge>" CSB_OPERATOR_BIN="$<TARGET_FILE:operator>"
          CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml"
  DEPENDS controller estimator sim_bridge operator NETNS PREFIX process. PROPERTIES TIMEOUT 60)
