# Every test executable is built and registered with csb_add_gtest() (cmake/CsbTesting.cmake); LCM tests run in a
# private network namespace (CSB_NETNS, tests/run_in_netns.sh), so that their traffic never leaves the machine and
# parallel tests cannot hear each other.
foreach(sub common lcm_util process path_planning models system sim_bridge snakeboard cassie_model hw_bridge
            hw_bridge_hil operator estimator controller tools fuzz reliability)
  add_subdirectory(${sub})
endforeach()

# Every case registered above (and the gtest cases discovered at build time) has a TIMEOUT.
add_test(NAME meta.EveryCaseHasATimeout
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_test_timeouts.py ${CMAKE_CTEST_COMMAND}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(meta.EveryCaseHasATimeout PROPERTIES TIMEOUT 60)

# Label `memcheck`: unit test executables under valgrind's memcheck (an invalid or uninitialised read, a bad free
# fails the case with exit 99). The executables are the model and solver libraries' own tests, without LCM, the
# simulator or slow sweeps, so that the label stays within about a minute on a loaded 2-core machine
# (`ctest -L memcheck`; tools/test runs it with the rest). Not in sanitizer builds (ASan and valgrind exclude each
# other).
find_program(CSB_VALGRIND valgrind)
if(CSB_VALGRIND AND NOT CSB_SANITIZE)
  # csb_add_memcheck(<target> <timeout s> [<gtest filter>])
  function(csb_add_memcheck target timeout)
    set(filter "*")
    if(ARGC GREATER 2)
      set(filter "${ARGV2}")
    endif()
    add_test(NAME memcheck.${target}
             COMMAND ${CSB_VALGRIND} --tool=memcheck --error-exitcode=99 --quiet --track-origins=yes
                     $<TARGET_FILE:${target}> --gtest_filter=${filter})
    set_tests_properties(memcheck.${target} PROPERTIES LABELS memcheck TIMEOUT ${timeout})
  endfunction()
  # Left out: the tool cases (a child process and matplotlib) and the long drive runs, the bulk of its time.
  csb_add_memcheck(snakeboard_tests 240
    "-SnakeboardSimTool.*:Integrator.ConstraintResidualsStayAtRoundOffOverALongDriveRun:Simulation.DriveGaitClimbsAndDescendsAnIncline")
  csb_add_memcheck(path_planning_path_test 120)
  csb_add_memcheck(path_planning_planner_test 120)
  # Left out: the randomised sweeps (hundreds of problems each); the KKT and warm-start cases stay.
  csb_add_memcheck(qp_active_set_qp_test 120 "-ActiveSetQp.RandomBalanceProblemsSatisfyKkt:ActiveSetQp.RandomDenseProblemsSatisfyKkt")
  csb_add_memcheck(qp_balance_qp_builder_test 120)
  csb_add_memcheck(qp_grasp_map_test 60)
  csb_add_memcheck(cassie_model_test_cassie_kinematics 120)
endif()
