# The basics of common/include (csb/geometry.h, the config reader csb/yaml_file.h, csb/fixed_queue.h,
# csb/transport_delay_window.h, csb/sample_clock.h) and the MuJoCo holders of
# common/mujoco.
csb_add_gtest(test_common SOURCES test_geometry.cc test_mujoco_handles.cc test_hip_yaw_range.cc test_yaml_file.cc
              test_fixed_queue.cc test_transport_delay_window.cc test_sample_clock.cc
              LIBS csb_common csb_mujoco csb_yaml_file DEFINES CSB_MODEL_DIR="${CSB_MODEL_DIR}" PREFIX common.)
