csb_add_gtest(test_models SOURCES test_models.cc model_fixture.cc LIBS csb_common csb_mujoco
              DEFINES CSB_MODEL_DIR="${CMAKE_SOURCE_DIR}/models" PREFIX models.)
csb_add_gtest(test_initial_pose SOURCES test_initial_pose.cc model_fixture.cc
              LIBS csb_initial_pose csb_common csb_mujoco DEFINES CSB_MODEL_DIR="${CMAKE_SOURCE_DIR}/models"
              PREFIX models.)
