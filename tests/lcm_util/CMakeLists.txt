foreach(test test_checked_subscription test_latency_histogram)
  csb_add_gtest(${test} SOURCES ${test}.cc LIBS csb_lcm_util PREFIX lcm_util.)
endforeach()
