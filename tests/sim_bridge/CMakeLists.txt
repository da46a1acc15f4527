if(TARGET sim_bridge)
  add_executable(test_sim_bridge_process test_sim_bridge_process.cc)
  target_compile_definitions(test_sim_bridge_process PRIVATE CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>")
  target_link_libraries(test_sim_bridge_process PRIVATE csb_process csb_pd_hold csb_lcm_util GTest::gtest_main)
  add_dependencies(test_sim_bridge_process sim_bridge)
  foreach(case LockstepStepsOncePerCommandWithConsistentClock SameSeedIsBitIdenticalDifferentSeedIsNot
               NanCommandIsCountedAndDropped BadStartupInputIsAClearErrorNotACrash ContradictoryOrAbsurdFlagsAreRefused
               ViewerWithoutADisplayIsRefused)
    add_test(NAME sim_bridge.process.${case}
             COMMAND ${CSB_NETNS} $<TARGET_FILE:test_sim_bridge_process> --gtest_filter=SimBridgeProcess.${case})
    set_tests_properties(sim_bridge.process.${case} PROPERTIES TIMEOUT 120)
  endforeach()

  add_executable(test_sensor_model test_sensor_model.cc)
  target_link_libraries(test_sensor_model PRIVATE csb_sim_bridge GTest::gtest_main)
  gtest_discover_tests(test_sensor_model TEST_PREFIX sim_bridge.)

  add_executable(test_state_snapshot test_state_snapshot.cc)
  target_compile_definitions(test_state_snapshot PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}")
  target_link_libraries(test_state_snapshot PRIVATE csb_sim_bridge GTest::gtest_main)
  gtest_discover_tests(test_state_snapshot TEST_PREFIX sim_bridge.)

  # The live viewer under a virtual X display (Mesa's software OpenGL), screenshotted with ImageMagick.
  find_program(CSB_XVFB_RUN xvfb-run REQUIRED)
  find_program(CSB_IMAGEMAGICK_IMPORT import REQUIRED)
  add_executable(test_sim_bridge_viewer test_sim_bridge_viewer.cc)
  target_compile_definitions(test_sim_bridge_viewer PRIVATE CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>")
  target_link_libraries(test_sim_bridge_viewer PRIVATE csb_process csb_pd_hold csb_lcm_util GTest::gtest_main)
  add_dependencies(test_sim_bridge_viewer sim_bridge)
  add_test(NAME sim_bridge.viewer.ScreenshotShowsCassieStandingOnTheBoard
           COMMAND ${CSB_NETNS} ${CSB_XVFB_RUN} -a -s "-screen 0 1280x800x24 -nolisten tcp"
                   $<TARGET_FILE:test_sim_bridge_viewer>)
  set_tests_properties(sim_bridge.viewer.ScreenshotShowsCassieStandingOnTheBoard PROPERTIES TIMEOUT 120)

  add_executable(test_model_variation test_model_variation.cc)
  target_compile_definitions(test_model_variation PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}")
  target_link_libraries(test_model_variation PRIVATE csb_sim_bridge GTest::gtest_main)
  gtest_discover_tests(test_model_variation TEST_PREFIX sim_bridge.)

  add_executable(test_start_pose test_start_pose.cc)
  target_compile_definitions(test_start_pose PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}")
  target_link_libraries(test_start_pose PRIVATE csb_sim_bridge GTest::gtest_main)
  gtest_discover_tests(test_start_pose TEST_PREFIX sim_bridge.)
endif()

if(TARGET sim_bridge)
  add_executable(bench_sim_bridge bench_sim_bridge.cc)
  target_compile_definitions(bench_sim_bridge PRIVATE CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>"
                             CSB_MODEL_DIR="${CSB_MODEL_DIR}")
  target_link_libraries(bench_sim_bridge PRIVATE csb_sim_bridge csb_pd_hold csb_process csb_lcm_util)
endif()
