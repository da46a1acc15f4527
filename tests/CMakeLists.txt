# Every test executable is built and registered with csb_add_gtest() (cmake/CsbTesting.cmake); LCM tests run in a
# private network namespace (CSB_NETNS, tests/run_in_netns.sh), so that their traffic never leaves the machine and
# parallel tests cannot hear each other.
foreach(sub common lcm_util process path_planning models system sim_bridge snakeboard cassie_model hw_bridge
            hw_bridge_hil operator estimator controller tools fuzz reliability)
  add_subdirectory(${sub})
endforeach()
