# Tests of the simplified snakeboard model and the snakeboard_sim tool; every test is named snakeboard.*.
csb_add_gtest(snakeboard_tests
  SOURCES test_dynamics.cc test_integrator.cc test_turning.cc test_gait.cc test_simulation.cc test_cross_check.cc
          test_sim_flags.cc test_snakeboard_sim_tool.cc
  LIBS csb_snakeboard_sim_support DEFINES SNAKEBOARD_SIM_PATH="$<TARGET_FILE:snakeboard_sim>"
  DEPENDS snakeboard_sim PREFIX snakeboard.)

add_executable(bench_snakeboard bench_snakeboard.cc)
target_link_libraries(bench_snakeboard PRIVATE csb_snakeboard benchmark::benchmark)
