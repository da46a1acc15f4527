# Tests of sim_bridge (sim_bridge.*): the process over LCM, its sensor model, snapshots, model variations and the
# live viewer; bench_sim_bridge is a benchmark, not run by ctest.
csb_add_gtest(test_sim_bridge_process SOURCES test_sim_bridge_process.cc LIBS csb_process csb_pd_hold csb_lcm_util
  DEFINES CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>" DEPENDS sim_bridge
  NETNS PREFIX sim_bridge.process. FILTER_PREFIX SimBridgeProcess. PROPERTIES TIMEOUT 120
  CASES LockstepStepsOncePerCommandWithConsistentClock SameSeedIsBitIdenticalDifferentSeedIsNot
        AnswersUpToTheTorqueDelayLateLeaveTheRunUnchanged
        NanCommandIsCountedAndDropped BadStartupInputIsAClearErrorNotACrash ContradictoryOrAbsurdFlagsAreRefused
        ViewerWithoutADisplayIsRefused)

csb_add_gtest(test_sensor_model SOURCES test_sensor_model.cc LIBS csb_sim_bridge PREFIX sim_bridge.)
csb_add_gtest(test_state_snapshot SOURCES test_state_snapshot.cc LIBS csb_sim_bridge
              DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" PREFIX sim_bridge.)
csb_add_gtest(test_model_variation SOURCES test_model_variation.cc LIBS csb_sim_bridge
              DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" PREFIX sim_bridge.)
csb_add_gtest(test_model_variation_file SOURCES test_model_variation_file.cc LIBS csb_sim_bridge
              DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}"
                      CSB_VARIATION_DIR="${PROJECT_SOURCE_DIR}/tools/scenario/variations" PREFIX sim_bridge.)
csb_add_gtest(test_wheel_rolling_resistance SOURCES test_wheel_rolling_resistance.cc LIBS csb_sim_bridge
              DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" PREFIX sim_bridge.)
csb_add_gtest(test_foot_bindings SOURCES test_foot_bindings.cc LIBS csb_sim_bridge
              DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" PREFIX sim_bridge.)

# The live viewer under a virtual X display (Mesa's software OpenGL), screenshotted with ImageMagick.
find_program(CSB_XVFB_RUN xvfb-run REQUIRED)
find_program(CSB_IMAGEMAGICK_IMPORT import REQUIRED)
csb_add_gtest(test_sim_bridge_viewer SOURCES test_sim_bridge_viewer.cc LIBS csb_process csb_pd_hold csb_lcm_util
  DEFINES CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>" DEPENDS sim_bridge
  NETNS RUNNER ${CSB_XVFB_RUN} -a -s "-screen 0 1280x800x24 -nolisten tcp"
  NAME sim_bridge.viewer.ScreenshotShowsCassieStandingOnTheBoard PROPERTIES TIMEOUT 120)

csb_add_gtest(test_start_pose SOURCES test_start_pose.cc LIBS csb_sim_bridge
              DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" PREFIX sim_bridge.)

add_executable(bench_sim_bridge bench_sim_bridge.cc)
target_compile_definitions(bench_sim_bridge PRIVATE CSB_SIM_BRIDGE="$<TARGET_FILE:sim_bridge>"
                           CSB_MODEL_DIR="${CSB_MODEL_DIR}")
target_link_libraries(bench_sim_bridge PRIVATE csb_sim_bridge csb_pd_hold csb_process csb_lcm_util)
