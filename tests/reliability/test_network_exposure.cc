// What the stack puts on the network (docs/network_security.md): every LCM datagram a process sends with the
// default URL leaves with IP TTL 0, so that no router forwards it off the host. Read from the IP headers of the
// datagrams themselves (IP_RECVTTL) in a private network namespace.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <csb/channels.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb {
namespace {

// Sockets on every port of LCM's multicast group that the default URL uses (mpudpm spreads the channels over
// ports 7667 to 8166), reporting the TTL of each datagram they receive.
class GroupListener {
 public:
  static constexpr int kFirstPort = 7667, kPorts = 500;

  GroupListener() {
    ok_ = true;
    for (int port = kFirstPort; port < kFirstPort + kPorts && ok_; ++port) ok_ = Listen(port);
  }
  ~GroupListener() {
    for (const pollfd& p : fds_) close(p.fd);
  }
  bool ok() const { return ok_; }

  // Receives for `seconds`; returns the count of datagrams per TTL seen.
  std::map<int, int> TtlCounts(double seconds) {
    std::map<int, int> counts;
    const int64_t end = MonotonicMicros() + static_cast<int64_t>(seconds * 1e6);
    while (MonotonicMicros() < end) {
      if (poll(fds_.data(), fds_.size(), 10) <= 0) continue;
      for (pollfd& p : fds_)
        if (p.revents & POLLIN) Receive(p.fd, &counts);
    }
    return counts;
  }

 private:
  bool Listen(int port) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) return false;
    fds_.push_back({fd, POLLIN, 0});
    const int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    setsockopt(fd, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_ANY);
    if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return false;
    ip_mreq group{};
    inet_pton(AF_INET, "239.255.76.67", &group.imr_multiaddr);
    group.imr_interface.s_addr = htonl(INADDR_ANY);
    return setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &group, sizeof group) == 0 &&
           setsockopt(fd, IPPROTO_IP, IP_RECVTTL, &one, sizeof one) == 0;
  }

  static void Receive(int fd, std::map<int, int>* counts) {
    char payload[65536], control[256];
    iovec iov{payload, sizeof payload};
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    if (recvmsg(fd, &msg, 0) < 0) return;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c))
      if (c->cmsg_level == IPPROTO_IP && c->cmsg_type == IP_TTL) ++(*counts)[*reinterpret_cast<int*>(CMSG_DATA(c))];
  }

  std::vector<pollfd> fds_;
  bool ok_ = false;
};

TEST(NetworkExposure, TheDefaultLcmUrlIsMulticastWithTtlZero) {
  const std::string url = channel::kDefaultLcmUrl;
  EXPECT_EQ(url.rfind("mpudpm://239.", 0), 0u) << url;  // 239/8: administratively scoped multicast
  EXPECT_NE(url.find("ttl=0"), std::string::npos) << url;
}

// The estimator and the controller publish their heartbeats from the start: each datagram's TTL is read.
TEST(NetworkExposure, EveryDatagramOfTheProcessesLeavesWithTtlZero) {
  GroupListener listener;
  ASSERT_TRUE(listener.ok()) << "cannot join the LCM group";
  const std::string dir = csb::test::TempPath("exposure");
  process::ChildProcess estimator({CSB_ESTIMATOR_BIN}, dir + "_estimator.log");
  // Long enough for a slow start on a loaded machine (the controller parses its model first).
  process::ChildProcess controller({CSB_CONTROLLER_BIN, "--duration", "4"}, dir + "_controller.log");
  const std::map<int, int> counts = listener.TtlCounts(3.5);
  int total = 0;
  for (const auto& [ttl, n] : counts) {
    std::printf("TTL %d: %d datagrams\n", ttl, n);
    total += n;
  }
  EXPECT_GE(total, 10);  // about 10 heartbeats per second from each process
  EXPECT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts.count(0), 1u);
}

// The measurement itself: a process given a URL with ttl=1 is seen sending with TTL 1.
TEST(NetworkExposure, ANonZeroTtlIsSeenWhenAsked) {
  GroupListener listener;
  ASSERT_TRUE(listener.ok()) << "cannot join the LCM group";
  const std::string dir = csb::test::TempPath("exposure_ttl1");
  process::ChildProcess controller(
      {CSB_CONTROLLER_BIN, "--duration", "4", "--lcm-url", "mpudpm://239.255.76.67:7667?ttl=1"}, dir + "_controller.log");
  const std::map<int, int> counts = listener.TtlCounts(3.5);
  EXPECT_GE(counts.count(1) ? counts.at(1) : 0, 5);
  EXPECT_EQ(counts.count(0), 0u);
}

}  // namespace
}  // namespace csb
