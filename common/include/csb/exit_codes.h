// The exit codes every process of the stack uses (README, "The processes"), so that a launcher or a test can tell
// a bad setup from a broken link from a vanished peer.
#pragma once

namespace csb {

inline constexpr int kExitOk = 0;                // done, or stopped by SIGINT/SIGTERM
inline constexpr int kExitBadConfiguration = 2;  // bad flags or configuration, a missing file included
inline constexpr int kExitTransport = 3;         // LCM, UDP or CAN failed
inline constexpr int kExitPeerGone = 4;          // the process it works with stopped answering

}  // namespace csb
