// hw_bridge: Cassie's UDP link and the board's CAN node <-> the stack's LCM messages, through the safety supervisor.
// Exit codes: 0 stopped by a signal, 2 bad flags or configuration (missing config file included), 3 a transport
// that cannot be opened (UDP bind, CAN interface or board socket, LCM). The bridge never gives up on a silent robot
// (it keeps sending the supervisor's output and reports stale input), so it has no "peer gone" exit.
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <csb/parse_flags.h>
#include "csb/channels.h"
#include "csb/exit_codes.h"
#include "csb/hw_bridge/can_transport.h"
#include "csb/hw_bridge/hw_bridge.h"
#include "csb/hw_bridge/supervisor_config.h"
#include "csb/hw_bridge/udp_transport.h"
#include "csb/stop_signal.h"

namespace {

// The board node's frames from a unix SOCK_SEQPACKET socket, one can_frame per record (robot_emulator, where the
// kernel has no CAN). Returns the descriptor, or -1 with the reason in *error.
int ConnectBoardSocket(const std::string& path, std::string* error) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const int fd = path.size() < sizeof address.sun_path ? socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0) : -1;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  if (fd < 0 || connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    *error = "cannot connect to board socket " + path + ": " + std::strerror(errno);
    if (fd >= 0) close(fd);
    return -1;
  }
  return fd;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace csb::hw_bridge;
  UdpConfig udp_config;
  std::string can_interface, can_socket;
  std::string config_path = CSB_HW_BRIDGE_DEFAULT_CONFIG;
  std::string lcm_url = csb::channel::kDefaultLcmUrl;
  bool no_board = false;

  CLI::App app{"Bridge between Cassie (UDP), the snakeboard's sensor node (SocketCAN) and LCM"};
  app.add_option("--robot-address", udp_config.robot_address, "robot IPv4 address")->capture_default_str();
  app.add_option("--robot-port", udp_config.robot_port, "robot UDP port")->capture_default_str();
  app.add_option("--local-address", udp_config.local_address, "our IPv4 address")->capture_default_str();
  app.add_option("--local-port", udp_config.local_port, "our UDP port")->capture_default_str();
  auto* can_flag = app.add_option("--can-interface", can_interface, "board CAN interface (e.g. can0)");
  auto* socket_flag = app.add_option("--can-socket", can_socket, "board frames from a unix SOCK_SEQPACKET socket")
                          ->excludes(can_flag);
  app.add_flag("--no-board", no_board, "run without the board's sensor node (no board_sensors_t)")
      ->excludes(can_flag)
      ->excludes(socket_flag);
  app.add_option("--config", config_path, "supervisor YAML")->capture_default_str();
  app.add_option("--lcm-url", lcm_url, "LCM URL")->capture_default_str();
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;
  if (can_interface.empty() && can_socket.empty() && !no_board) {
    std::cerr << "hw_bridge: no board: give --can-interface IFACE (the board's CAN bus, e.g. can0), or --no-board "
                 "to run without the board's sensors\n";
    return csb::kExitBadConfiguration;
  }

  std::string error;
  const std::optional<SupervisorConfig> config = LoadSupervisorConfig(config_path, &error);
  sockaddr_in unused{};
  if (config && !ParseIpv4(udp_config.robot_address, udp_config.robot_port, &unused))
    error = "robot address '" + udp_config.robot_address + "' is not an IPv4 address";
  else if (config && !ParseIpv4(udp_config.local_address, udp_config.local_port, &unused))
    error = "local address '" + udp_config.local_address + "' is not an IPv4 address";
  if (!config || !error.empty()) {
    std::cerr << "hw_bridge: " << error << "\n";
    return csb::kExitBadConfiguration;
  }
  UdpTransport udp;
  if (!udp.Open(udp_config, &error)) {
    std::cerr << "hw_bridge: " << error << "\n";
    return csb::kExitTransport;
  }
  std::optional<CanTransport> can;
  if (!can_interface.empty() || !can_socket.empty()) {
    const int fd = can_interface.empty() ? ConnectBoardSocket(can_socket, &error)
                                         : OpenBoardCanSocket(can_interface, &error);
    if (fd < 0) {
      std::cerr << "hw_bridge: " << error << "\n";
      return csb::kExitTransport;
    }
    can.emplace(fd);
  }
  csb::Lcm lcm(lcm_url);
  if (!lcm.good()) {
    std::cerr << "hw_bridge: cannot open LCM at '" << lcm_url << "'\n";
    return csb::kExitTransport;
  }

  std::cout << "hw_bridge: robot " << udp_config.robot_address << ":" << udp_config.robot_port << ", local "
            << udp_config.local_address << ":" << udp_config.local_port << ", board "
            << (can_socket.empty() ? (can_interface.empty() ? "none" : can_interface) : can_socket) << ", config "
            << config_path << "\n"
            << DescribeSupervisorConfig(*config) << std::flush;

  prctl(PR_SET_TIMERSLACK, 1UL);  // wake-ups within ~1 us of the 0.5 ms period, not the default 50 us
  volatile std::sig_atomic_t* stop = csb::InstallStopSignals();
  HwBridge bridge(&lcm, std::move(udp), std::move(can), *config, HwBridgeTiming{});
  return bridge.Run(stop);
}
