# Path geometry, corner rounding and the planner (ctest names path_planning.*).
foreach(name path planner)
  add_executable(path_planning_${name}_test ${name}_test.cc)
  target_link_libraries(path_planning_${name}_test PRIVATE csb_path_planning GTest::gtest_main)
  gtest_discover_tests(path_planning_${name}_test TEST_PREFIX "path_planning.")
endforeach()
