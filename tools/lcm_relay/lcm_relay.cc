#include "lcm_relay.h"

#include <cstdlib>

namespace csb::lcm_relay {
namespace {

// The UDP ports an LCM URL's network uses: udpm one, mpudpm `nports` (LCM's default 500) from the first. The
// multicast group does not separate two networks on one host: Linux hands a datagram to every socket bound to its
// port whatever group it was sent to (IP_MULTICAST_ALL), so only disjoint ports keep them apart.
struct PortRange {
  std::string provider;
  long first = 7667, count = 1;
  bool Overlaps(const PortRange& o) const { return first < o.first + o.count && o.first < first + count; }
};

long NumberAfter(const std::string& s, const std::string& key, long fallback) {
  const size_t at = s.find(key);
  return at == std::string::npos ? fallback : std::strtol(s.c_str() + at + key.size(), nullptr, 10);
}

PortRange PortsOf(const std::string& url) {
  PortRange r;
  const size_t sep = url.find("://");
  r.provider = url.substr(0, sep);
  if (sep == std::string::npos) return r;
  const std::string address = url.substr(sep + 3, url.find('?') == std::string::npos ? std::string::npos
                                                                                       : url.find('?') - sep - 3);
  r.first = NumberAfter(address, ":", 7667);
  if (r.provider == "mpudpm") r.count = NumberAfter(url, "nports=", 500);
  return r;
}

}  // namespace

std::string CheckUrls(const std::string& from_url, const std::string& to_url) {
  if (from_url.empty() || to_url.empty()) return "both --from and --to need an LCM URL";
  const PortRange from = PortsOf(from_url), to = PortsOf(to_url);
  if (from.Overlaps(to))
    return "--from (" + from_url + ") and --to (" + to_url + ") share UDP ports, so the relay would hear its own " +
           "output: give --to a port outside " + std::to_string(from.first) + "-" +
           std::to_string(from.first + from.count - 1);
  return "";
}

LcmRelay::LcmRelay(lcm::LCM* from, lcm::LCM* to, const std::string& channels) : to_(to) {
  from->subscribe(channels, &LcmRelay::Forward, this);
}

void LcmRelay::Forward(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (to_->publish(channel, rbuf->data, rbuf->data_size) == 0)
    ++relayed_;
  else
    ++failed_;
}

}  // namespace csb::lcm_relay
