// csb::Lcm: the lcm::LCM every process, tool and test creates, safe against LCM 1.3.1's mpudpm teardown hang.
//
// The race (lcm/lcm_mpudpm.c at v1.3.1): the first publish, subscribe or getFileno() of an mpudpm handle starts its
// receive thread and runs a self test, which subscribes to an internal channel on a port of its own, sees its
// datagram come back, and unsubscribes; the unsubscribe closes that port's socket at once. The receive thread has
// just read the datagram from that socket and drains it with recvmsg() on a copy of the descriptor number, taken
// under the receive lock but used without it, until the socket would block; it looks at the changed socket list
// only after that. When the process opens another descriptor between the close and the thread's next recvmsg()
// (a loaded machine preempts the thread there), the number is reused: a blocking socket (the next handle's send
// socket, a udpm handle's, a UDP or CAN socket of a bridge) leaves the receive thread asleep in recvmsg() on a
// socket nothing sends to, for good. It shows only when the handle is destroyed: lcm_destroy() writes the exit
// byte to the thread's pipe and joins a thread that never gets back to select().
//
// The remedy: a handle is created and its receive side set up (getFileno()) in one process-wide critical
// section, and the descriptor numbers the self test freed are at once taken by non-blocking, unbound UDP sockets
// that the handle keeps until lcm_destroy() has joined its thread. A stale recvmsg() then meets a socket that
// returns EAGAIN, and the thread goes back to select() with its real sockets. Nothing of the handle's behaviour
// changes (the same URL, the same sockets); it costs one or two descriptors per handle.
//
// What is left of the race is a line: when the thread's recvmsg() comes between the close and the placeholder, it
// fails with EBADF and the thread prints `udp_read_packet -- recvmsg: Bad file descriptor` (or select()'s twin)
// and goes back to select(), harmlessly. The constructor diverts stderr from before the self test until the
// receive thread is seen asleep in select() (/proc/self/task/TID/syscall) with the placeholders in place, so a
// line printed late by a preempted thread is inside the diversion too, and passes everything else through. The
// diversion is the process's: create handles before other threads print much (the pipe does not block, and what
// does not fit in it is lost) or fork children (one forked meanwhile keeps the pipe as its stderr).
//
// The teardown line `lcm_mpudpm.c thread_msg_pipe write: cancel_select: Bad file descriptor` comes from the same
// function: lcm_destroy() closes the thread's pipe and only then unsubscribes what is still subscribed, and each
// unsubscribe writes a wake-up byte to the closed pipe. Unsubscribing first would close sockets under a live
// receive thread, which is the race above, so the handle's destructor keeps lcm_destroy()'s order and passes
// everything LCM writes to stderr meanwhile through, except that one known line.
//
// udpm and memq handles are left as they are: udpm's unsubscribe closes no socket.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

namespace csb {

namespace detail {
// stderr sent into a pipe while LCM runs code that prints the known lines above; Restore() passes everything else
// on to the real stderr, in order. Holds nothing when not diverted.
class StderrDiversion {
 public:
  StderrDiversion() = default;
  ~StderrDiversion() { Restore(); }
  StderrDiversion(const StderrDiversion&) = delete;
  StderrDiversion& operator=(const StderrDiversion&) = delete;

  void Begin();    // leaves stderr as it is when the pipe or the copy cannot be made
  void Restore();  // no-op when not diverted

 private:
  int saved_ = -1;  // the real stderr
  int pipe_ = -1;   // the read end of what was written meanwhile
};

// Constructed before and destroyed after the lcm::LCM base of csb::Lcm: it holds the process-wide lock across
// the handle's creation and destruction, and the descriptors that stand in for the ones the self test freed.
class LcmReceiveGuard {
 protected:
  LcmReceiveGuard();
  ~LcmReceiveGuard();
  LcmReceiveGuard(const LcmReceiveGuard&) = delete;
  LcmReceiveGuard& operator=(const LcmReceiveGuard&) = delete;

  std::unique_lock<std::mutex> lock_;
  std::vector<int> placeholders_;    // non-blocking UDP sockets on the numbers the self test freed
  StderrDiversion teardown_stderr_;  // during lcm_destroy()
};
}  // namespace detail

class Lcm : private detail::LcmReceiveGuard, public lcm::LCM {
 public:
  // `url` as lcm::LCM takes it ("" : $LCM_DEFAULT_URL or LCM's default).
  explicit Lcm(const std::string& url = "");
  ~Lcm();

  // Whether the handle is an mpudpm one (its receive side is then set up at construction).
  bool multi_port() const { return multi_port_; }

 private:
  bool multi_port_ = false;
};

}  // namespace csb
