include(GoogleTest)

# Runs a command in a private network namespace with multicast on loopback, so LCM traffic never leaves the
# machine and parallel tests cannot hear each other. Usage in add_test: COMMAND ${CSB_NETNS} <cmd> <args...>
set(CSB_NETNS ${CMAKE_CURRENT_SOURCE_DIR}/run_in_netns.sh CACHE INTERNAL "private network namespace runner")

foreach(sub common lcm_util process path_planning models system sim_bridge snakeboard cassie_model hw_bridge hw_bridge_hil operator estimator controller tools fuzz reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
