# Owning handles for MuJoCo's model and data, loading a model file with one error wording, and a scene's custom
# numerics by name.
add_library(csb_mujoco src/mujoco_handles.cc src/scene_numeric.cc)
target_include_directories(csb_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csb_mujoco PUBLIC mujoco::mujoco)
