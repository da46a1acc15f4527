# Finds every dependency and stops with the Debian package to install when one is missing.

macro(csb_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install the Debian package '${package}' (or run tools/setup)")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
csb_require(Eigen3_FOUND "Eigen3" "libeigen3-dev")

find_package(Ceres QUIET)
csb_require(Ceres_FOUND "Ceres Solver" "libceres-dev")

find_package(mujoco 2.2 QUIET)
csb_require(mujoco_FOUND "MuJoCo 2.2" "libmujoco-dev")

# GLFW: the OpenGL window of sim_bridge --viewer and the context of tools/render.
find_package(glfw3 3.3 QUIET)
csb_require(glfw3_FOUND "GLFW 3" "libglfw3-dev")

find_package(urdfdom QUIET)
csb_require(urdfdom_FOUND "urdfdom" "liburdfdom-dev")

find_package(GTest QUIET)
csb_require(GTest_FOUND "GoogleTest" "libgtest-dev")

find_package(benchmark QUIET)
csb_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")

find_package(yaml-cpp QUIET)
csb_require(yaml-cpp_FOUND "yaml-cpp" "libyaml-cpp-dev")

find_package(CLI11 QUIET)
csb_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(Threads REQUIRED)

# liblcm-dev's pkg-config file names glib without depending on its -dev package: find LCM directly.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp)
find_library(LCM_LIBRARY lcm)
find_program(LCM_GEN lcm-gen)
csb_require(LCM_INCLUDE_DIR "LCM headers" "liblcm-dev")
csb_require(LCM_LIBRARY "LCM library" "liblcm-dev")
csb_require(LCM_GEN "lcm-gen" "liblcm-bin")
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES
  IMPORTED_LOCATION ${LCM_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})

find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_package(Java COMPONENTS Development QUIET)
