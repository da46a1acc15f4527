foreach(test test_checked_subscription test_latency_histogram)
  csb_add_gtest(${test} SOURCES ${test}.cc LIBS csb_lcm_util PREFIX lcm_util.)
endforeach()
# The log recorder over LCM: in a private network namespace.
csb_add_gtest(test_log_recorder SOURCES test_log_recorder.cc LIBS csb_lcm_util NETNS PREFIX lcm_util.)
