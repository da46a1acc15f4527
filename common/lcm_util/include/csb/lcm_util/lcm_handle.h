// Helpers for driving an LCM instance from a loop without ever blocking forever.
#pragma once

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

namespace csb {

// Creates an LCM instance for `url` and exits with a clear message when it cannot (bad URL, no multicast route).
// Configuration error tier: called before any loop starts.
void RequireGood(const lcm::LCM& lcm, const std::string& url);

// Handles every message already queued, waiting at most `timeout_ms` for the first one, and at most
// `max_messages` (< 0: no limit) so that a loop with other duties is not held by a steady stream.
// Returns the number handled, or -1 on an LCM error.
int HandleAvailable(lcm::LCM* lcm, int timeout_ms, int max_messages = -1);

// The same with a timeout in microseconds (a 2 kHz loop cannot wait in whole milliseconds).
int HandleAvailableMicros(lcm::LCM* lcm, int64_t timeout_us);

}  // namespace csb
