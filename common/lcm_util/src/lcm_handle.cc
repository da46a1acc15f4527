#include "csb/lcm_util/lcm_handle.h"

#include <poll.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace csb {

void RequireGood(const lcm::LCM& lcm, const std::string& url) {
  if (!lcm.good()) {
    std::fprintf(stderr,
                 "error: cannot open LCM at '%s' (bad URL, or no multicast route: "
                 "'ip route add 224.0.0.0/4 dev lo')\n",
                 url.c_str());
    std::exit(2);
  }
}

int HandleAvailable(lcm::LCM* lcm, int timeout_ms, int max_messages) {
  int handled = 0;
  int r = lcm->handleTimeout(timeout_ms);
  while (r > 0) {
    ++handled;
    if (max_messages >= 0 && handled >= max_messages) break;
    r = lcm->handleTimeout(0);
  }
  // A signal interrupting the wait is no transport failure: the caller's loop looks at its stop flag.
  if (r < 0) return errno == EINTR ? handled : -1;
  return handled;
}

int HandleAvailableMicros(lcm::LCM* lcm, int64_t timeout_us) {
  if (timeout_us < 0) timeout_us = 0;
  pollfd fd{lcm->getFileno(), POLLIN, 0};
  const timespec timeout{static_cast<time_t>(timeout_us / 1000000), static_cast<long>(timeout_us % 1000000) * 1000};
  const int ready = ppoll(&fd, 1, &timeout, nullptr);
  if (ready < 0) return errno == EINTR ? 0 : -1;
  if (ready == 0) return 0;
  return HandleAvailable(lcm, 0);
}

}  // namespace csb
