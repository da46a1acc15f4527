add_executable(test_models test_models.cc model_fixture.cc)
target_link_libraries(test_models PRIVATE csb_common csb_mujoco GTest::gtest_main)
target_compile_definitions(test_models PRIVATE CSB_MODEL_DIR="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(test_models TEST_PREFIX models. DISCOVERY_TIMEOUT 30)

add_executable(test_initial_pose test_initial_pose.cc model_fixture.cc)
target_link_libraries(test_initial_pose PRIVATE csb_initial_pose csb_common csb_mujoco GTest::gtest_main)
target_compile_definitions(test_initial_pose PRIVATE CSB_MODEL_DIR="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(test_initial_pose TEST_PREFIX models. DISCOVERY_TIMEOUT 30)
