if(TARGET scenario)
  add_executable(test_scenarios test_scenarios.cc)
  target_compile_definitions(test_scenarios PRIVATE CSB_SCENARIO="$<TARGET_FILE:scenario>")
  target_link_libraries(test_scenarios PRIVATE csb_process yaml-cpp GTest::gtest_main)
  add_dependencies(test_scenarios scenario)
  foreach(case StandsOnTheBoardFor20Seconds RecoversFromALateralPush VelocityTrackingFromRest CircleHoldsTheHeading
               SinusoidWithLeanStaysInsideTheFrictionCone SinusoidWithoutLeanExceedsTheFrictionCone
               ObstaclesArePassedWithClearance)
    add_test(NAME system.${case} COMMAND ${CSB_NETNS} $<TARGET_FILE:test_scenarios> --gtest_filter=System.${case})
    set_tests_properties(system.${case} PROPERTIES TIMEOUT 900)
  endforeach()

  add_executable(test_riding_envelope test_riding_envelope.cc)
  target_compile_definitions(test_riding_envelope PRIVATE CSB_SCENARIO="$<TARGET_FILE:scenario>")
  target_link_libraries(test_riding_envelope PRIVATE csb_process yaml-cpp GTest::gtest_main)
  add_dependencies(test_riding_envelope scenario)
  foreach(case ReachesAndHoldsOneMetrePerSecondFromRest RisesToHalfAMetrePerSecondWithinTenSeconds
               BrakesFromOneToPointThreeWithinEightSeconds FollowsASpeedProfileToRest StopComesToRestAndStays
               SinusoidFromOneMetrePerSecondWithLeanStaysInsideTheCone
               SinusoidFromOneMetrePerSecondWithoutLeanReachesTheCone CircleAtPointEightHoldsTheHeading
               HoldsPointThreeUpOneDegree HoldsPointFiveDownOneDegree RidesOutAPushAtHalfAMetrePerSecond)
    add_test(NAME system.envelope.${case} COMMAND ${CSB_NETNS} $<TARGET_FILE:test_riding_envelope>
             --gtest_filter=RidingEnvelope.${case})
    set_tests_properties(system.envelope.${case} PROPERTIES TIMEOUT 900)
  endforeach()
endif()

if(TARGET csb_controller AND TARGET csb_sim_bridge)
  set(targets bench_controller_tick)
  # The no-allocation check replaces the global allocator: not in sanitizer builds, which own it.
  if(NOT CSB_SANITIZE)
    list(APPEND targets test_controller_no_allocation)
  endif()
  foreach(target ${targets})
    add_executable(${target} ${target}.cc)
    target_compile_definitions(${target} PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}"
      CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml")
    target_link_libraries(${target} PRIVATE csb_controller csb_sim_bridge)
  endforeach()
  if(NOT CSB_SANITIZE)
    target_include_directories(test_controller_no_allocation PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
    target_link_libraries(test_controller_no_allocation PRIVATE GTest::gtest_main)
    gtest_discover_tests(test_controller_no_allocation TEST_PREFIX system.)
  endif()
endif()
