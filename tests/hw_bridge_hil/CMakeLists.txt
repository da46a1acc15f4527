# Tests of robot_emulator (hw_bridge_hil.*): its library's parts on their own, and the two-host
# hardware-in-the-loop test (robot and user PC in two network namespaces joined by a veth pair).
if(TARGET csb_robot_emulator)
  add_executable(test_robot_emulator trace_csv.cc
    test_drive_model.cc
    test_robot_input_gate.cc
    test_board_frame_sink.cc
    test_robot_state_packet.cc
    test_radio_schedule.cc
    test_emulator_trace.cc
    test_robot_emulator.cc)
  target_link_libraries(test_robot_emulator PRIVATE csb_robot_emulator GTest::gtest_main)
  target_compile_definitions(test_robot_emulator PRIVATE CSB_SCENE="${CSB_MODEL_DIR}/scene_flat.xml")
  set_target_properties(test_robot_emulator PROPERTIES CROSSCOMPILING_EMULATOR ${CSB_NETNS})
  gtest_discover_tests(test_robot_emulator TEST_PREFIX "hw_bridge_hil." DISCOVERY_TIMEOUT 30)
endif()

find_program(CSB_IP_BINARY ip PATHS /usr/sbin /sbin)
find_program(CSB_CHRT_BINARY chrt)
if(TARGET robot_emulator AND TARGET hw_bridge AND TARGET estimator AND TARGET controller AND TARGET operator
   AND CSB_IP_BINARY AND CSB_CHRT_BINARY)
  add_executable(test_two_host_hil test_two_host_hil.cc hil_network.cc status_listener.cc trace_csv.cc)
  target_link_libraries(test_two_host_hil PRIVATE csb_process csb_common csb_lcmtypes lcm::lcm yaml-cpp
                        GTest::gtest_main)
  target_compile_definitions(test_two_host_hil PRIVATE
    ROBOT_EMULATOR="$<TARGET_FILE:robot_emulator>" HW_BRIDGE="$<TARGET_FILE:hw_bridge>"
    ESTIMATOR="$<TARGET_FILE:estimator>" CONTROLLER="$<TARGET_FILE:controller>" OPERATOR="$<TARGET_FILE:operator>"
    CONTROLLER_CONFIG="${PROJECT_SOURCE_DIR}/controller/config/controller.yaml"
    HW_BRIDGE_CONFIG="${CSB_HW_BRIDGE_CONFIG}" IP_BINARY="${CSB_IP_BINARY}" CHRT_BINARY="${CSB_CHRT_BINARY}")
  add_dependencies(test_two_host_hil robot_emulator hw_bridge estimator controller operator)
  # Not under CSB_NETNS: the test makes its own two namespaces. About 30 s of wall time (20 s of standing).
  add_test(NAME hw_bridge_hil.TwoHostHil.StandsOnTheBoardThenDampsWhenTheControllerDies
           COMMAND test_two_host_hil --gtest_filter=TwoHostHil.StandsOnTheBoardThenDampsWhenTheControllerDies)
  set_tests_properties(hw_bridge_hil.TwoHostHil.StandsOnTheBoardThenDampsWhenTheControllerDies PROPERTIES
                       TIMEOUT 180 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" RUN_SERIAL TRUE LABELS wallclock)
  # About 46 s of wall time: start-up, 30 s of riding, 9 s of standing (braked to rest) after the radio's switch.
  set(csb_ride_test TwoHostHil.RidesAtHalfAMetrePerSecondOverTheRobotsProtocolThenStandsOnTheRadioSwitch)
  add_test(NAME hw_bridge_hil.${csb_ride_test} COMMAND test_two_host_hil --gtest_filter=${csb_ride_test})
  set_tests_properties(hw_bridge_hil.${csb_ride_test} PROPERTIES
                       TIMEOUT 180 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" RUN_SERIAL TRUE LABELS wallclock)
endif()

# The user PC's firewall (hw_bridge/config/user_pc.nft) on the same two-namespace network. Root and nft needed; it
# says it skipped otherwise. Not under CSB_NETNS: the test makes its own namespaces.
find_program(CSB_NFT_BINARY nft PATHS /usr/sbin /sbin)
if(CSB_IP_BINARY)
  set(csb_nft "${CSB_NFT_BINARY}")
  if(NOT CSB_NFT_BINARY)
    set(csb_nft "")
  endif()
  add_executable(test_user_pc_firewall test_user_pc_firewall.cc hil_network.cc)
  target_link_libraries(test_user_pc_firewall PRIVATE csb_process GTest::gtest_main)
  target_compile_definitions(test_user_pc_firewall PRIVATE IP_BINARY="${CSB_IP_BINARY}" NFT_BINARY="${csb_nft}"
                             USER_PC_RULESET="${PROJECT_SOURCE_DIR}/hw_bridge/config/user_pc.nft")
  add_test(NAME hw_bridge_hil.UserPcFirewall.OnlyTheRobotsLinkPassesAndLcmStaysOnThePc
           COMMAND test_user_pc_firewall --gtest_filter=UserPcFirewall.OnlyTheRobotsLinkPassesAndLcmStaysOnThePc)
  set_tests_properties(hw_bridge_hil.UserPcFirewall.OnlyTheRobotsLinkPassesAndLcmStaysOnThePc PROPERTIES
                       TIMEOUT 60 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()
