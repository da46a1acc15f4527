# Fault injection (ctest names reliability.*): the fault proxy's parts, and faults injected into the simulation
# loop with their pass conditions (docs/reliability.md). Each case runs in its own private network namespace.
csb_add_gtest(test_fault_proxy SOURCES test_fault_proxy.cc LIBS csb_fault_proxy
  NETNS NAME reliability.fault_proxy PROPERTIES TIMEOUT 60)

# Wall-clock cases run under SCHED_FIFO where allowed, as the stack does on the robot's computer.
csb_add_gtest(test_faults_in_the_loop SOURCES test_faults_in_the_loop.cc
  LIBS csb_process csb_lcm_util csb_common yaml-cpp lcm::lcm
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" CSB_SIM_BRIDGE_BIN="$<TARGET_FILE:sim_bridge>"
          CSB_ESTIMATOR_BIN="$<TARGET_FILE:estimator>" CSB_CONTROLLER_BIN="$<TARGET_FILE:controller>"
          CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml" CSB_MODEL_DIR="${CSB_MODEL_DIR}"
  DEPENDS scenario fault_proxy sim_bridge estimator controller
  NETNS RUNNER ${CMAKE_SOURCE_DIR}/tests/run_realtime.sh
  PREFIX reliability. FILTER_PREFIX FaultsInTheLoop. PROPERTIES TIMEOUT 300
  CASES VelocityScenarioWithTenPercentStateLoss StandRidesOutA20msStateBlackout
        VelocityRidesOutA20msStateBlackoutAtSpeed FrozenImuIsDetectedWithin50ms
        StandWithAYawGyroBiasStaysWithinTheStandingBounds StandHoldsHeightWithA3msStateDelay
        StandHoldsHeightWith3msDelayAnd1msJitter VelocityMeetsItsBoundsWith3msDelayAnd1msJitter
        KilledControllerZeroesTheTorquesAndARestartCommandsAgain
        KilledEstimatorBringsDampingWithin10msAndARestartCommandsAgain)
# The kill cases time the safe state against the wall clock under SCHED_FIFO: alone, so that no other real-time
# test competes with them for the two cores.
set_tests_properties(reliability.KilledControllerZeroesTheTorquesAndARestartCommandsAgain
                     reliability.KilledEstimatorBringsDampingWithin10msAndARestartCommandsAgain
                     PROPERTIES RUN_SERIAL TRUE LABELS wallclock)

csb_add_gtest(test_network_exposure SOURCES test_network_exposure.cc LIBS csb_process csb_lcm_util
  DEFINES CSB_ESTIMATOR_BIN="$<TARGET_FILE:estimator>" CSB_CONTROLLER_BIN="$<TARGET_FILE:controller>"
  DEPENDS estimator controller NETNS NAME reliability.network_exposure PROPERTIES TIMEOUT 60)
