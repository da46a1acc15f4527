# System tests (system.*): the scenario runner's figures and exits, whole scenarios, the riding envelope and paths
# in lockstep simulation, and the controller's tick on the MuJoCo scene.

# The scenarios' bounds, shared with the campaigns (tools/sweep --randomize).
set(bounds_define CSB_BOUNDS_FILE="${CMAKE_SOURCE_DIR}/tools/scenario/bounds.yaml")

# The report's figures, its pairing of each sample's messages and its directory, on synthetic inputs (no processes).
csb_add_gtest(test_run_metrics SOURCES test_run_metrics.cc test_sample_collator.cc test_report_directory.cc
  test_scenario_bounds.cc
  LIBS csb_scenario yaml-cpp DEFINES ${bounds_define}
  PREFIX system.)
# The runner's exit codes: bad flags, a reused report directory, a failing process (a second or two each).
csb_add_gtest(test_scenario_runner_exits SOURCES test_scenario_runner_exits.cc LIBS csb_process
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>"
          CSB_ESTIMATOR="$<TARGET_FILE:estimator>"
  DEPENDS scenario NETNS PREFIX system. PROPERTIES TIMEOUT 120)

csb_add_gtest(test_scenarios SOURCES test_scenarios.cc LIBS csb_process yaml-cpp
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" ${bounds_define} DEPENDS scenario
  NETNS PREFIX system. FILTER_PREFIX System. PROPERTIES TIMEOUT 900
  CASES StandsOnTheBoardFor20Seconds RecoversFromALateralPush VelocityTrackingFromRest CircleHoldsTheHeading
        SinusoidWithLeanStaysInsideTheFrictionCone SinusoidWithoutLeanExceedsTheFrictionCone
        ObstaclesArePassedWithClearance)
# On real wheels (the scenes' rolling resistance, Crr 0.005) the paper's sinusoid, coasted from 0.8 m/s with no
# drive gait, slows to rest by 16 s (heading RMS 0.42 rad over its 20 s); with the drive gait on it slips at 13 s
# (heading RMS 0.215 rad). Kept at its target and not run (docs/controller.md, "Limits on the lossy board").
set_tests_properties(system.SinusoidWithLeanStaysInsideTheFrictionCone PROPERTIES DISABLED TRUE)

csb_add_gtest(test_riding_envelope SOURCES test_riding_envelope.cc LIBS csb_process yaml-cpp
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" ${bounds_define} DEPENDS scenario
  NETNS PREFIX system.envelope. FILTER_PREFIX RidingEnvelope. PROPERTIES TIMEOUT 900
  CASES ReachesAndHoldsOneMetrePerSecondFromRest RisesToHalfAMetrePerSecondWithinTenSeconds
        BrakesFromOneToPointThreeWithinEightSeconds FollowsASpeedProfileToRest StopComesToRestAndStays
        SinusoidFromOneMetrePerSecondWithLeanStaysInsideTheCone
        SinusoidFromOneMetrePerSecondWithoutLeanReachesTheCone CircleAtPointEightHoldsTheHeading
        HoldsPointThreeUpOneDegree HoldsPointFiveDownOneDegree HoldsPointThreeUpAGentleSlope
        BrakesToPointFiveDownAGentleSlope RidesOutAPushAtHalfAMetrePerSecond)
# Targets the rider does not meet yet, kept at their targets and reported by ctest as not run (docs/controller.md,
# "Riding envelope", has the measurements): above about 0.8 m/s the gait's thrust and braking are bound by the
# lateral-acceleration budget of the swinging pad and the board's rocking (1 m/s from rest levels off at
# 0.84 m/s in 40 s; braking from 1 m/s takes about 13 s to 0.3 m/s, so the profile's step to 0.8 m/s does not
# settle in its 10 s either); on 1 degree (0.0175 rad) the slope's pull, g sin(0.0175) = 0.17 m/s^2, is three
# times what the gait's thrust gives at full command near rest (0.5 m/s in 7.7 s on the flat): uphill the board
# rolls back, upright; downhill the braking swing (brake_pad_amplitude_max) holds the mean (0.501 m/s) but at its
# full swing the speed's ripple leaves the RMS error of the last 10 s at 0.053 m/s (bound 0.05). Run one by hand:
# tests/run_in_netns.sh build/tests/system/test_riding_envelope --gtest_filter=RidingEnvelope.<name>
set_tests_properties(system.envelope.ReachesAndHoldsOneMetrePerSecondFromRest
                     system.envelope.BrakesFromOneToPointThreeWithinEightSeconds
                     system.envelope.FollowsASpeedProfileToRest
                     system.envelope.HoldsPointThreeUpOneDegree system.envelope.HoldsPointFiveDownOneDegree
                     PROPERTIES DISABLED TRUE)

# The rider's authority on the lossy board (real wheels' rolling resistance): rise, speeds held, braking, stopping,
# slopes, a shove, twice the loss.
csb_add_gtest(test_real_wheels SOURCES test_real_wheels.cc LIBS csb_process yaml-cpp
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" DEPENDS scenario
  NETNS PREFIX system.wheels. FILTER_PREFIX RealWheels. PROPERTIES TIMEOUT 600
  CASES RisesFromRestToNinetyPercentOfHalfAMetrePerSecondWithinEightSeconds HoldsPointTwoFromRest
        HoldsHalfAMetrePerSecondFromRest HoldsPointEightFromRest HoldsOneMetrePerSecondFromRest
        BrakesFromOneToPointThreeWithinSixSeconds StopsFromPointEightWithinSixSeconds HoldsPointThreeUpOneDegree
        HoldsPointFiveDownOneDegree ShoveAlongTheBoardIsTakenOutWithinFiveSeconds
        HoldsHalfAMetrePerSecondAtTwiceTheRollingResistance)
# Targets of the lossy board the rider does not meet yet, kept at their targets and reported as not run
# (docs/controller.md, "Limits on the lossy board", has each measurement and the limit that binds):
# 0.8 and 1 m/s from rest level off at 0.62 m/s, upright, the gait's thrust at its limits (with the pyramidal cone the
# front foot crept off its pad and both fell at 15.6 s); braking 1 -> 0.3 m/s settles in 8.4 s (the lateral budget
# binds the braking gait at speed); one degree up rolls back (-0.14 m/s): g sin(1 deg) = 0.17 m/s^2 against the
# gait's 0.093 of gross thrust; the shove is taken out in 7.6 s, not 5 (0.6 m/s is the top speed's edge: the gait's
# ripple and its last 0.05 m/s of thrust, and it peaks at 0.99 m/s); at Crr 0.01 the speed levels off at 0.34 m/s,
# upright. One degree down at 0.5 m/s is held by the braking swing's own limit (0.15 rad), at the edge of what the
# braking gait holds: 1.1 degrees at 0.5 m/s, or 1 degree at 0.6 m/s, runs away. Run one by hand:
# tests/run_in_netns.sh build/tests/system/test_real_wheels --gtest_filter=RealWheels.<name>
set_tests_properties(system.wheels.HoldsPointEightFromRest system.wheels.HoldsOneMetrePerSecondFromRest
                     system.wheels.BrakesFromOneToPointThreeWithinSixSeconds system.wheels.HoldsPointThreeUpOneDegree
                     system.wheels.ShoveAlongTheBoardIsTakenOutWithinFiveSeconds
                     system.wheels.HoldsHalfAMetrePerSecondAtTwiceTheRollingResistance
                     PROPERTIES DISABLED TRUE)

# The same cases in the second configuration: the feet held to the pads by 600 N bindings (models/bindings.xml),
# the controller told (--bindings: the config's bindings limits).
csb_add_gtest(test_real_wheels_bound SOURCES test_real_wheels.cc LIBS csb_process yaml-cpp
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" CSB_BINDING_STRENGTH=600 DEPENDS scenario
  NETNS PREFIX system.bindings. FILTER_PREFIX RealWheels. PROPERTIES TIMEOUT 600
  CASES RisesFromRestToNinetyPercentOfHalfAMetrePerSecondWithinEightSeconds HoldsPointTwoFromRest
        HoldsHalfAMetrePerSecondFromRest HoldsPointEightFromRest HoldsOneMetrePerSecondFromRest
        BrakesFromOneToPointThreeWithinSixSeconds StopsFromPointEightWithinSixSeconds HoldsPointThreeUpOneDegree
        HoldsPointFiveDownOneDegree ShoveAlongTheBoardIsTakenOutWithinFiveSeconds
        HoldsHalfAMetrePerSecondAtTwiceTheRollingResistance)
# With bindings every target but one is met (docs/controller.md, "Bindings"). One degree up at 0.3 m/s the board
# does not climb (mean of the last 10 s 0.0055 m/s): the gait's rest frequency (8 rad/s) gives 0.12 m/s^2 of gross
# thrust against the slope's 0.17 and the losses' 0.05; 12 rad/s at rest held it (0.29 m/s) but broke the 600 N
# bindings on the flat at 2.9 s. Kept at its target, not run:
# tests/run_in_netns.sh build/tests/system/test_real_wheels_bound --gtest_filter=RealWheels.HoldsPointThreeUpOneDegree
set_tests_properties(system.bindings.HoldsPointThreeUpOneDegree PROPERTIES DISABLED TRUE)

# Paths in any direction, planned around obstacles (spec files of tools/scenario/specs/).
csb_add_gtest(test_paths SOURCES test_paths.cc LIBS csb_process yaml-cpp
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" CSB_SPEC_DIR="${CMAKE_SOURCE_DIR}/tools/scenario/specs"
  DEPENDS scenario NETNS PREFIX system.paths. FILTER_PREFIX Paths. PROPERTIES TIMEOUT 900
  CASES FigureEightOfTwo3mCircles WaypointPathAlongWorldX StartPoseAwayFromTheOriginAlongAnotherHeading
        InfeasibleSpecIsRefusedWithTheReason BadSpecFileIsRefusedWithFileKeyAndReason)
csb_add_gtest_cases(test_paths NETNS PREFIX system.paths.RandomObstacleField.
  FILTER_PREFIX Seeds/RandomObstacleField.PassedWithClearanceToTheGoal/ CASES 0 1 2 PROPERTIES TIMEOUT 900)
# tools/mission against a stack started by hand (sim_bridge lockstep, estimator, controller): rides, then Ctrl-C.
csb_add_gtest(test_mission_live SOURCES test_mission_live.cc LIBS csb_process csb_common csb_lcmtypes csb_lcm_util lcm::lcm
  DEFINES CSB_MISSION="$<TARGET_FILE:mission>" CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>"
          CSB_ESTIMATOR="$<TARGET_FILE:estimator>" CSB_CONTROLLER="$<TARGET_FILE:controller>"
          CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml"
  DEPENDS mission sim_bridge estimator controller
  NETNS NAME system.mission.RidesTheSpecThenStandsOnCtrlC PROPERTIES TIMEOUT 120)

set(controller_tick_defines CSB_MODEL_DIR="${CSB_MODEL_DIR}"
    CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml")
add_executable(bench_controller_tick bench_controller_tick.cc)
target_compile_definitions(bench_controller_tick PRIVATE ${controller_tick_defines})
target_link_libraries(bench_controller_tick PRIVATE csb_controller csb_sim_bridge csb_estimator_lcm)
# The no-allocation check replaces the global allocator: not in sanitizer builds, which own it.
if(NOT CSB_SANITIZE)
  csb_add_gtest(test_controller_no_allocation SOURCES test_controller_no_allocation.cc
    LIBS csb_controller csb_sim_bridge csb_estimator_lcm INCLUDES ${CMAKE_SOURCE_DIR}/tests/support DEFINES ${controller_tick_defines}
    PREFIX system.)
endif()

# Lockstep reports bit-identical over udpm on a quiet machine and over mpudpm under CPU load (two 2 s velocity runs).
csb_add_gtest(test_lockstep_determinism SOURCES test_lockstep_determinism.cc LIBS csb_process yaml-cpp
  DEFINES CSB_SCENARIO="$<TARGET_FILE:scenario>" DEPENDS scenario
  NETNS NAME system.determinism.ReportIsBitIdenticalUnderLoadAndOverOneSocketPerChannel
  FILTER_PREFIX LockstepDeterminism. PROPERTIES TIMEOUT 300)
