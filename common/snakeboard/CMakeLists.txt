# Simplified snakeboard model (Ostrowski): dynamics, RK4 integrator, gaits, turning geometry. Its command-line
# tool is tools/snakeboard_sim.
add_library(csb_snakeboard
  src/parameters.cc
  src/status.cc
  src/dynamics.cc
  src/integrator.cc
  src/gait.cc
  src/turning.cc
  src/simulation.cc)
target_include_directories(csb_snakeboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_snakeboard PUBLIC csb_common Eigen3::Eigen)

# The parameters as a YAML "snakeboard:" section (fitted values from tools/identify).
add_library(csb_snakeboard_yaml src/parameters_yaml.cc)
target_link_libraries(csb_snakeboard_yaml PUBLIC csb_snakeboard PRIVATE csb_yaml_file)
