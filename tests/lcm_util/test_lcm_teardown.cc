// csb::Lcm against LCM 1.3.1's mpudpm teardown hang (csb/lcm_util/lcm.h): hundreds of handles created, subscribed
// by name and by regex, published to and destroyed under CPU load, each beside a blocking socket opened right
// after it (what turned a stale receive into a hang), without one teardown that waits and without LCM's teardown
// error line. Runs in a private network namespace; a hang fails on the case's TIMEOUT.
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <csb/channels.h>
#include <csb/lcm_util/lcm.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/monotonic_clock.h>

#include "temp_path.h"

namespace csb {
namespace {

constexpr int kCycles = 300;

// Threads that keep every core busy, so that LCM's receive threads are preempted where a quiet machine would
// not preempt them.
class CpuLoad {
 public:
  explicit CpuLoad(unsigned threads) {
    for (unsigned k = 0; k < threads; ++k) {
      threads_.emplace_back([this] {
        uint64_t x = 1;
        while (!stop_.load(std::memory_order_relaxed)) x = x * 6364136223846793005ULL + 1;
        sink_.fetch_add(x, std::memory_order_relaxed);
      });
    }
  }
  ~CpuLoad() {
    stop_ = true;
    for (std::thread& t : threads_) t.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> sink_{0};
  std::vector<std::thread> threads_;
};

// stderr into a file for the scope, read back by text().
class CapturedStderr {
 public:
  CapturedStderr() : path_(csb::test::TempPath("lcm_teardown_stderr.txt")) {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    std::FILE* f = std::fopen(path_.c_str(), "w");
    dup2(fileno(f), STDERR_FILENO);
    std::fclose(f);
  }
  ~CapturedStderr() {
    Restore();
    unlink(path_.c_str());
  }
  void Restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
  }
  std::string text() const {
    std::ifstream in(path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string path_;
  int saved_ = -1;
};

struct Counter {
  int named = 0, regex = 0;
  void Named(const lcm::ReceiveBuffer*, const std::string&) { ++named; }
  void Regex(const lcm::ReceiveBuffer*, const std::string&) { ++regex; }
};

// Publishes on `channel` every 20 ms until `count` grows, for at most 2 s. Returns whether it grew.
bool PublishUntilHeard(Lcm* publisher, Lcm* subscriber, const std::string& channel, const int* count) {
  const int before = *count;
  const uint8_t payload[16] = {1, 2, 3};
  const int64_t end = MonotonicMicros() + 2000000;
  while (*count == before && MonotonicMicros() < end) {
    publisher->publish(channel, payload, sizeof(payload));
    HandleAvailable(subscriber, 20);
  }
  return *count > before;
}

TEST(LcmTeardown, HundredsOfHandlesUnderLoadNeverHangAndPrintNoTeardownError) {
  const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
  CpuLoad load(2 * cores);
  CapturedStderr captured;
  int named_heard = 0, regex_heard = 0;
  int64_t slowest_teardown_us = 0;
  const int64_t start = MonotonicMicros();
  for (int k = 0; k < kCycles; ++k) {
    Counter counter;
    int64_t teardown_start = 0;
    {
      Lcm subscriber(channel::kDefaultLcmUrl);
      // A blocking datagram socket opened right after the handle, as a bridge or the next handle opens one.
      const int blocking = socket(AF_INET, SOCK_DGRAM, 0);
      Lcm publisher(channel::kDefaultLcmUrl);
      ASSERT_TRUE(subscriber.good() && publisher.good());
      const std::string name = "STRESS_NAMED_" + std::to_string(k % 11);
      subscriber.subscribe(name, &Counter::Named, &counter);
      subscriber.subscribe("STRESS_RE_.*", &Counter::Regex, &counter);
      named_heard += PublishUntilHeard(&publisher, &subscriber, name, &counter.named);
      regex_heard += PublishUntilHeard(&publisher, &subscriber, "STRESS_RE_" + std::to_string(k % 5), &counter.regex);
      close(blocking);
      teardown_start = MonotonicMicros();
    }
    slowest_teardown_us = std::max(slowest_teardown_us, MonotonicMicros() - teardown_start);
  }
  const double seconds = (MonotonicMicros() - start) * 1e-6;
  captured.Restore();
  const std::string err = captured.text();
  std::printf("%d cycles in %.1f s beside %u busy threads; slowest teardown %.1f ms\n", kCycles, seconds, 2 * cores,
              slowest_teardown_us * 1e-3);

  EXPECT_EQ(named_heard, kCycles);
  EXPECT_EQ(regex_heard, kCycles);
  EXPECT_LT(slowest_teardown_us, 1000000);  // a teardown joins a thread that is in select(): milliseconds
  EXPECT_EQ(err.find("Bad file descriptor"), std::string::npos) << err;
  EXPECT_EQ(err.find("recvmsg"), std::string::npos) << err;
}

// The diversion around the self test and the teardown drops LCM's known race lines and nothing else: a process's
// own errors written meanwhile reach its stderr whole and in order.
TEST(LcmTeardown, StderrDiversionDropsOnlyTheKnownRaceLines) {
  CapturedStderr captured;
  {
    detail::StderrDiversion diversion;
    diversion.Begin();
    std::fprintf(stderr, "controller: first line\n");
    std::fprintf(stderr, "udp_read_packet -- recvmsg: Bad file descriptor\n");
    std::fprintf(stderr, "udp_read_packet -- select() failed:: Bad file descriptor\n");
    std::fprintf(stderr, "lcm_mpudpm.c thread_msg_pipe write: cancel_select: Bad file descriptor\n");
    std::fprintf(stderr, "udp_read_packet -- recvmsg: Connection refused\n");
    std::fprintf(stderr, "estimator: Bad file descriptor on /dev/can0\n");
    std::fprintf(stderr, "last line, unterminated");
    diversion.Restore();
    std::fprintf(stderr, "\nafter\n");
  }
  captured.Restore();
  EXPECT_EQ(captured.text(),
            "controller: first line\n"
            "udp_read_packet -- recvmsg: Connection refused\n"
            "estimator: Bad file descriptor on /dev/can0\n"
            "last line, unterminated\n"
            "after\n");
}

}  // namespace
}  // namespace csb
