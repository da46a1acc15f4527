# Tests of the reduced Cassie model (names cassie_model.*) and its benchmark (not run by ctest).
set(CASSIE_MODEL_TESTS
  test_cassie_model
  test_cassie_kinematics
  test_cassie_dynamics
  test_achilles_loop
  test_mujoco_cross_check
)
# The no-allocation check replaces the global allocator: not in sanitizer builds, which own it.
if(NOT CSB_SANITIZE)
  list(APPEND CASSIE_MODEL_TESTS test_no_allocation)
endif()
foreach(test ${CASSIE_MODEL_TESTS})
  csb_add_gtest(cassie_model_${test} SOURCES ${test}.cc LIBS csb_cassie_model csb_mujoco GTest::gmock
                DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" INCLUDES ${CMAKE_SOURCE_DIR}/tests/support
                PREFIX cassie_model.)
endforeach()

add_executable(bench_cassie_model bench_cassie_model.cc)
target_link_libraries(bench_cassie_model PRIVATE csb_cassie_model benchmark::benchmark)
target_compile_definitions(bench_cassie_model PRIVATE CSB_MODEL_DIR="${CSB_MODEL_DIR}")
