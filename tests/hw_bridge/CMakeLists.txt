# Tests of hw_bridge (all named hw_bridge.*), run inside a private network namespace because they open real
# UDP sockets on 127.0.0.x and LCM multicast. bench_hw_bridge is a benchmark, not run by ctest.
csb_add_gtest(test_hw_bridge
  SOURCES test_cassie_out.cc test_cassie_user_in.cc test_robot_output_conversion.cc test_sequence_header.cc
          test_udp_transport.cc test_board_can_protocol.cc test_can_transport.cc test_supervisor_config.cc
          test_safety_supervisor.cc test_packet_json.cc test_bridge_cycle.cc robot_peer.cc
  LIBS csb_hw_bridge DEFINES CSB_HW_BRIDGE_CONFIG_FILE="${CSB_HW_BRIDGE_CONFIG}" NETNS PREFIX hw_bridge.)

# The per-cycle path does not allocate: its own executable because it replaces the global allocator. No sockets.
# Not in sanitizer builds, where the sanitizers own the allocator.
if(NOT CSB_SANITIZE)
  csb_add_gtest(test_hw_bridge_no_allocation SOURCES test_hw_bridge_no_allocation.cc robot_peer.cc
    LIBS csb_hw_bridge INCLUDES ${CMAKE_SOURCE_DIR}/tests/support
    DEFINES CSB_HW_BRIDGE_CONFIG_FILE="${CSB_HW_BRIDGE_CONFIG}" PREFIX hw_bridge.)
endif()

# Starts the real hw_bridge binary against a small robot peer on loopback addresses.
csb_add_gtest(test_hw_bridge_integration SOURCES test_hw_bridge_integration.cc robot_peer.cc LIBS csb_hw_bridge
  DEFINES HW_BRIDGE_BINARY="$<TARGET_FILE:hw_bridge>" DEPENDS hw_bridge NETNS PREFIX hw_bridge.
  PROPERTIES TIMEOUT 60)

add_executable(bench_hw_bridge bench_hw_bridge.cc robot_peer.cc)
target_link_libraries(bench_hw_bridge PRIVATE csb_hw_bridge benchmark::benchmark Threads::Threads)
