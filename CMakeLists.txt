cmake_minimum_required(VERSION 3.22)
project(cassie_snakeboard LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# Every automatic variable the code leaves unset starts as the same non-zero pattern (0xFE bytes: a NaN in a
# double), so a read of one gives the same wrong answer every run instead of whatever the stack held. The members
# are initialised in the code; this makes a miss reproducible (and the memcheck label finds it).
add_compile_options(-ftrivial-auto-var-init=pattern)

option(CSB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Wall-time budgets of the tests scale with the build: sanitized code runs several times slower. Tests that hold
# real-time bounds carry the label `wallclock`; tools/sanitize_test leaves them out.
set(CSB_TEST_TIME_SCALE 1)
if(CSB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(CSB_TEST_TIME_SCALE 5)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CsbDependencies)
include(CsbTesting)

enable_testing()

# Where the processes find models/ when run from the build tree; the installed launcher (tools/launcher) finds them
# in share/cassie_snakeboard/models and passes the scene to sim_bridge with --scene.
set(CSB_MODEL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)

foreach(dir lcmtypes common estimator controller sim_bridge hw_bridge tools tests)
  add_subdirectory(${dir})
endforeach()
