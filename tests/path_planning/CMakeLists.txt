# Path geometry, corner rounding and the planner (ctest names path_planning.*).
foreach(name path planner)
  csb_add_gtest(path_planning_${name}_test SOURCES test_${name}.cc LIBS csb_path_planning PREFIX path_planning.)
endforeach()
