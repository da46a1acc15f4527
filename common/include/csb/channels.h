// LCM channel names of the stack, in one place. tools/python/csb_tools/channels.py is the Python twin.
#pragma once

namespace csb::channel {

inline constexpr char kRobotOutput[] = "CASSIE_OUTPUT";          // robot_output_t, sim_bridge | hw_bridge
inline constexpr char kBoardSensors[] = "BOARD_SENSORS";         // board_sensors_t, sim_bridge | hw_bridge
inline constexpr char kMotorCommand[] = "CASSIE_COMMAND";        // motor_command_t, controller
inline constexpr char kRobotState[] = "CASSIE_STATE";            // robot_state_t, estimator
inline constexpr char kBoardState[] = "BOARD_STATE";             // board_state_t, estimator
inline constexpr char kOperatorCommand[] = "OPERATOR_COMMAND";   // operator_command_t, tools
inline constexpr char kControllerDebug[] = "CONTROLLER_DEBUG";   // controller_debug_t, controller
inline constexpr char kGroundTruth[] = "SIM_GROUND_TRUTH";       // ground_truth_t, sim_bridge only
inline constexpr char kStatusPrefix[] = "STATUS_";               // process_status_t, "STATUS_<process>"
// The processes of the stack that publish a heartbeat, kStatusPrefix + name. Over mpudpm a subscriber to a channel
// by name listens on its port at once; one by regex learns a channel's port from the channel map the publishers
// broadcast on request and every 5 s, and may hear nothing of it for seconds: heartbeats are subscribed by name.
inline constexpr const char* kStackProcesses[] = {"sim_bridge", "hw_bridge",  "estimator",
                                                  "controller", "operator", "fault_proxy"};

// LCM URL of the stack's default: multicast that never leaves the host (ttl=0), over mpudpm, which spreads the
// channels over ports 7667-8166 so that each process wakes only for the channels it subscribes to (udpm sends
// every channel to one port and wakes every process for every message: docs/realtime.md, "Transport").
inline constexpr char kDefaultLcmUrl[] = "mpudpm://239.255.76.67:7667?ttl=0";

// Where tools/lcm-spy's relay (tools/lcm_relay) republishes the stack's traffic for Java's lcm-spy, which speaks
// udpm only: a port outside the default URL's 7667-8166 (a host hands a multicast datagram to every socket bound
// to its port, whatever the group).
inline constexpr char kSpyLcmUrl[] = "udpm://239.255.76.67:7666?ttl=0";

}  // namespace csb::channel
