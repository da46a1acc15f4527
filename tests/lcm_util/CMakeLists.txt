foreach(test test_checked_subscription test_latency_histogram)
  csb_add_gtest(${test} SOURCES ${test}.cc LIBS csb_lcm_util PREFIX lcm_util.)
endforeach()
# The log recorder over LCM: in a private network namespace.
csb_add_gtest(test_log_recorder SOURCES test_log_recorder.cc LIBS csb_lcm_util NETNS PREFIX lcm_util.)
# csb::Lcm's teardown under load: 300 create/subscribe/publish/destroy cycles, about 10 s on a loaded 2-core machine.
csb_add_gtest(test_lcm_teardown SOURCES test_lcm_teardown.cc LIBS csb_lcm_util NETNS PREFIX lcm_util.
              PROPERTIES TIMEOUT 120)
