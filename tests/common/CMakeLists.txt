# The header-only basics of common/include (csb/geometry.h) and the MuJoCo holders of common/mujoco.
add_executable(test_common test_geometry.cc test_mujoco_handles.cc test_hip_yaw_range.cc)
target_compile_definitions(test_common PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}")
target_link_libraries(test_common PRIVATE csb_common csb_mujoco GTest::gtest_main)
gtest_discover_tests(test_common TEST_PREFIX common.)
