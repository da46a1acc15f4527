add_library(csb_pd_hold pd_hold/joint_pd_hold.cc)
target_include_directories(csb_pd_hold PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pd_hold)
target_link_libraries(csb_pd_hold PUBLIC csb_common csb_lcmtypes)

add_executable(pd_hold pd_hold/main.cc)
target_link_libraries(pd_hold PRIVATE csb_pd_hold csb_lcm_util CLI11::CLI11)
install(TARGETS pd_hold RUNTIME DESTINATION bin)

add_library(csb_scenario scenario/scenario.cc scenario/contact_figures.cc scenario/run_metrics.cc
  scenario/report_directory.cc scenario/scenario_runner.cc scenario/speed_steps.cc scenario/scenario_spec_file.cc
  scenario/mission_player.cc scenario/sample_collator.cc)
target_include_directories(csb_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scenario)
target_link_libraries(csb_scenario PUBLIC csb_lcm_util csb_process csb_common csb_lcmtypes csb_path_planning
                      csb_cassie_board_sim PRIVATE csb_yaml_file csb_mujoco)

add_executable(scenario scenario/main.cc)
target_compile_definitions(scenario PRIVATE
  CSB_BUILD_DIR="${CMAKE_BINARY_DIR}" CSB_MODEL_DIR="${CSB_MODEL_DIR}"
  CSB_CONTROLLER_CONFIG="${CMAKE_SOURCE_DIR}/controller/config/controller.yaml"
  CSB_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot")
target_link_libraries(scenario PRIVATE csb_scenario CLI11::CLI11)
add_dependencies(scenario controller sim_bridge estimator)
install(TARGETS scenario RUNTIME DESTINATION bin)
install(DIRECTORY scenario/specs/ DESTINATION share/csb/specs FILES_MATCHING PATTERN "*.yaml")

# mission: a spec's operator part against the running stack (simulated or real).
add_executable(mission mission/main.cc)
target_link_libraries(mission PRIVATE csb_scenario CLI11::CLI11)
install(TARGETS mission RUNTIME DESTINATION bin)

# identify: the simplified snakeboard model's parameters fitted to a logged run (Ceres).
add_library(csb_identify identify/board_trajectory.cc identify/shape_track.cc identify/window_prediction.cc
  identify/parameter_fit.cc identify/identify_report.cc identify/coast_fit.cc)
target_include_directories(csb_identify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/identify)
target_link_libraries(csb_identify PUBLIC csb_snakeboard_yaml csb_common csb_lcmtypes lcm::lcm Ceres::ceres)
add_executable(identify identify/main.cc)
target_link_libraries(identify PRIVATE csb_identify CLI11::CLI11)
install(TARGETS identify RUNTIME DESTINATION bin)

add_subdirectory(fault_proxy)
add_subdirectory(lcm_relay)
add_subdirectory(lcm_record)
add_subdirectory(operator)
add_subdirectory(teleop)
add_subdirectory(launcher)
add_subdirectory(snakeboard_sim)

# render: a logged run drawn offscreen with MuJoCo into an MP4 (GLFW for the OpenGL context, ffmpeg to encode).
add_library(csb_render render/qpos_frames.cc render/offscreen_renderer.cc render/video_encoder.cc
  render/report_scene.cc)
target_include_directories(csb_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(csb_render PUBLIC mujoco::mujoco csb_mujoco glfw csb_common csb_lcmtypes lcm::lcm PRIVATE yaml-cpp)
add_executable(render render/main.cc)
target_link_libraries(render PRIVATE csb_render CLI11::CLI11)
install(TARGETS render RUNTIME DESTINATION bin)
