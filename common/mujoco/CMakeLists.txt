# Owning handles for MuJoCo's model and data, and loading a model file with one error wording.
add_library(csb_mujoco src/mujoco_handles.cc)
target_include_directories(csb_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_mujoco PUBLIC mujoco::mujoco)
