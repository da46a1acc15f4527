# Header-only basics shared by every process: joint order, channel names, geometry (csb/geometry.h).
add_library(csb_common INTERFACE)
target_include_directories(csb_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_common INTERFACE Eigen3::Eigen)

# The one reader of the processes' YAML config files (csb/yaml_file.h) and its error (csb/config_error.h).
add_library(csb_yaml_file src/yaml_file.cc)
target_link_libraries(csb_yaml_file PUBLIC csb_common yaml-cpp)

# One library per concern, each in its own folder with include/csb/<area>/ and src/.
foreach(sub lcm_util process snakeboard path_planning cassie_model mujoco)
  add_subdirectory(${sub})
endforeach()
