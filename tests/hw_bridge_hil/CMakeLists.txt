# Tests of robot_emulator (hw_bridge_hil.*): its library's parts on their own, and the two-host
# hardware-in-the-loop test (robot and user PC in two network namespaces joined by a veth pair).
csb_add_gtest(test_robot_emulator
  SOURCES trace_csv.cc test_drive_model.cc test_robot_input_gate.cc test_board_frame_sink.cc
          test_robot_state_packet.cc test_radio_schedule.cc test_emulator_trace.cc test_robot_emulator.cc
  LIBS csb_robot_emulator DEFINES CSB_SCENE="${CSB_MODEL_DIR}/scene_flat.xml" NETNS PREFIX hw_bridge_hil.)

# iproute2 and util-linux (tools/setup): the namespaces' network and SCHED_FIFO.
find_program(CSB_IP_BINARY ip PATHS /usr/sbin /sbin REQUIRED)
find_program(CSB_CHRT_BINARY chrt REQUIRED)
# Not under CSB_NETNS: the test makes its own two namespaces. The stand case takes about 30 s of wall time (20 s of
# standing); the ride about 46 s (start-up, 30 s of riding, 9 s of standing, braked to rest, after the radio's switch).
csb_add_gtest(test_two_host_hil SOURCES test_two_host_hil.cc hil_network.cc status_listener.cc trace_csv.cc
  LIBS csb_process csb_common csb_lcmtypes csb_lcm_util lcm::lcm yaml-cpp
  DEFINES ROBOT_EMULATOR="$<TARGET_FILE:robot_emulator>" HW_BRIDGE="$<TARGET_FILE:hw_bridge>"
          ESTIMATOR="$<TARGET_FILE:estimator>" CONTROLLER="$<TARGET_FILE:controller>"
          OPERATOR="$<TARGET_FILE:operator>"
          CONTROLLER_CONFIG="${PROJECT_SOURCE_DIR}/controller/config/controller.yaml"
          HW_BRIDGE_CONFIG="${CSB_HW_BRIDGE_CONFIG}" IP_BINARY="${CSB_IP_BINARY}" CHRT_BINARY="${CSB_CHRT_BINARY}"
  DEPENDS robot_emulator hw_bridge estimator controller operator
  PREFIX hw_bridge_hil.TwoHostHil. FILTER_PREFIX TwoHostHil.
  CASES StandsOnTheBoardThenDampsWhenTheControllerDies
        RidesAtHalfAMetrePerSecondOverTheRobotsProtocolThenStandsOnTheRadioSwitch
  PROPERTIES TIMEOUT 180 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" RUN_SERIAL TRUE LABELS wallclock)
# On the lossy board (the scenes' rolling resistance) the ride holds its speed (mean 0.502 m/s, RMS error 0.022 m/s),
# stands on the switch (at rest 4.5 s after it) and drifts 0.058 m sideways (bound 0.2 m): the radio's centred turn
# stick holds a straight course through the path follower (tools/operator/radio_map.h). With the heading loop alone
# the board crept 0.54 m aside in the 30 s.

# The user PC's firewall (hw_bridge/config/user_pc.nft) on the same two-namespace network. Root and nft needed; it
# says it skipped otherwise. Not under CSB_NETNS: the test makes its own namespaces.
find_program(CSB_NFT_BINARY nft PATHS /usr/sbin /sbin)
set(csb_nft "${CSB_NFT_BINARY}")
if(NOT CSB_NFT_BINARY)
  set(csb_nft "")
endif()
csb_add_gtest(test_user_pc_firewall SOURCES test_user_pc_firewall.cc hil_network.cc LIBS csb_process
  DEFINES IP_BINARY="${CSB_IP_BINARY}" NFT_BINARY="${csb_nft}"
          USER_PC_RULESET="${PROJECT_SOURCE_DIR}/hw_bridge/config/user_pc.nft"
  PREFIX hw_bridge_hil.UserPcFirewall. FILTER_PREFIX UserPcFirewall.
  CASES OnlyTheRobotsLinkPassesAndLcmStaysOnThePc
  PROPERTIES TIMEOUT 60 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
