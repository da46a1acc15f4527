# Header-only basics shared by every process: joint order, channel names, geometry (csb/geometry.h).
add_library(csb_common INTERFACE)
target_include_directories(csb_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_common INTERFACE Eigen3::Eigen)

# One library per concern, each in its own folder with include/csb/<area>/ and src/.
foreach(sub lcm_util process snakeboard path_planning cassie_model mujoco)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
