// Cost of one bridge cycle, and the latency the bridge adds: robot datagram in -> robot_output_t out on LCM, and
// motor_command_t in -> command datagram out. The latency benchmarks run the real HwBridge loop in a thread
// against RobotPeer on loopback, so run them in the private network namespace:
//   tests/run_in_netns.sh build-hw/tests/hw_bridge/bench_hw_bridge
#include <poll.h>
#include <sys/prctl.h>

#include <benchmark/benchmark.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <thread>
#include <vector>

#include "csb/channels.h"
#include "csb/hw_bridge/bridge_cycle.h"
#include "csb/hw_bridge/hw_bridge.h"
#include "csb/hw_bridge/robot_output_conversion.h"
#include "robot_peer.h"

namespace csb::hw_bridge {
namespace {

using Clock = std::chrono::steady_clock;
constexpr char kNeedsNamespace[] = "needs 127.0.0.3/127.0.0.100 and LCM multicast: run inside tests/run_in_netns.sh";

void ReportPercentiles(benchmark::State& state, std::vector<double>* us) {
  if (us->empty()) return;
  std::sort(us->begin(), us->end());
  state.counters["median_us"] = (*us)[us->size() / 2];
  state.counters["p99_us"] = (*us)[std::min(us->size() - 1, us->size() * 99 / 100)];
  state.counters["max_us"] = us->back();
}

// BridgeCycle, everything the bridge computes per cycle except the I/O: the robot datagram to robot_output_t and its
// encoding, the controller's command through the supervisor, the command datagram.
void BM_CycleCompute(benchmark::State& state) {
  std::array<uint8_t, kRobotDatagramSize> in{};
  PackCassieOut(testing::TypicalState(), in.data() + kHeaderSize);
  std::array<uint8_t, kCommandDatagramSize> out{};
  BridgeCycle cycle{SupervisorConfig{}};
  csb::motor_command_t command{};
  for (double& t : command.torque) t = 120;
  int64_t utime = 0;
  uint8_t seq = 0;
  for (auto _ : state) {
    utime += 500;
    in[0] = seq++;
    benchmark::DoNotOptimize(cycle.OnRobotDatagram(in.data(), utime));
    benchmark::DoNotOptimize(cycle.EncodeRobotOutput());
    command.utime = utime;
    command.sample_seq = cycle.latest_sample_seq();
    benchmark::DoNotOptimize(cycle.OnCommand(command, utime));
    cycle.WriteCommandDatagram(utime, out.data());
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_CycleCompute);

// The bridge running in its own thread with its own LCM, as the process would.
class BridgeThread {
 public:
  BridgeThread() : lcm_(csb::channel::kDefaultLcmUrl) {
    UdpConfig config;
    config.robot_address = testing::kPeerRobotAddress;
    config.local_address = testing::kPeerBridgeAddress;
    UdpTransport udp;
    std::string error;
    ok_ = lcm_.good() && udp.Open(config, &error);
    if (!ok_) return;
    bridge_ = std::make_unique<HwBridge>(&lcm_, std::move(udp), std::nullopt, SupervisorConfig{}, HwBridgeTiming{});
    thread_ = std::thread([this] {
      prctl(PR_SET_TIMERSLACK, 1UL);  // as hw_bridge's main does: wake-ups within ~1 us, not the default 50 us
      bridge_->Run(&stop_);
    });
  }
  ~BridgeThread() { Stop(); }
  bool ok() const { return ok_; }
  // Stops the loop; the bridge's own figures may then be read.
  const HwBridge& Stop() {
    stop_ = 1;
    if (thread_.joinable()) thread_.join();
    return *bridge_;
  }

 private:
  csb::Lcm lcm_;
  bool ok_ = false;
  std::unique_ptr<HwBridge> bridge_;
  volatile std::sig_atomic_t stop_ = 0;
  std::thread thread_;
};

struct Listener {
  int64_t last_seq = -1;
  bool got = false;
  void OnOutput(const lcm::ReceiveBuffer*, const std::string&, const csb::robot_output_t* msg) {
    last_seq = msg->seq;
    got = true;
  }
};

// Waits for the next robot_output_t; false after a second without one.
bool AwaitOutput(lcm::LCM* lcm, Listener* listener) {
  listener->got = false;
  const auto deadline = Clock::now() + std::chrono::seconds(1);
  while (!listener->got && Clock::now() < deadline) lcm->handleTimeout(100);
  return listener->got;
}

void DrainPeer(testing::RobotPeer* peer) {
  CassieUserIn ignored;
  while (peer->ReceiveCommand(0, &ignored)) {
  }
}

void BM_DatagramToLcm(benchmark::State& state) {
  testing::RobotPeer peer;
  BridgeThread bridge;
  csb::Lcm lcm(csb::channel::kDefaultLcmUrl);
  if (!peer.ok() || !bridge.ok() || !lcm.good()) {
    state.SkipWithError(kNeedsNamespace);
    return;
  }
  Listener listener;
  lcm.subscribe(csb::channel::kRobotOutput, &Listener::OnOutput, &listener);
  const CassieOut robot_state = testing::TypicalState();
  std::vector<double> us;
  for (auto _ : state) {
    DrainPeer(&peer);
    const auto t0 = Clock::now();
    peer.SendState(robot_state);
    if (!AwaitOutput(&lcm, &listener)) {
      state.SkipWithError("no robot_output_t within 1 s");
      break;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  ReportPercentiles(state, &us);
}
BENCHMARK(BM_DatagramToLcm)->Iterations(3000)->UseRealTime();

void BM_LcmCommandToDatagram(benchmark::State& state) {
  testing::RobotPeer peer;
  BridgeThread bridge;
  csb::Lcm lcm(csb::channel::kDefaultLcmUrl);
  if (!peer.ok() || !bridge.ok() || !lcm.good()) {
    state.SkipWithError(kNeedsNamespace);
    return;
  }
  Listener listener;
  lcm.subscribe(csb::channel::kRobotOutput, &Listener::OnOutput, &listener);
  const CassieOut robot_state = testing::TypicalState();
  csb::motor_command_t command{};
  std::vector<double> us;
  int k = 0;
  for (auto _ : state) {
    DrainPeer(&peer);
    peer.SendState(robot_state);
    if (!AwaitOutput(&lcm, &listener)) {
      state.SkipWithError("no robot_output_t within 1 s");
      break;
    }
    // A torque value of its own marks this command's datagram among the bridge's periodic ones.
    const float mark = static_cast<float>(1 + (k++ % 50));
    command.utime = k;
    command.sample_seq = listener.last_seq;
    for (double& t : command.torque) t = mark;
    const auto t0 = Clock::now();
    lcm.publish(csb::channel::kMotorCommand, &command);
    CassieUserIn sent;
    bool seen = false;
    while (!seen && peer.ReceiveCommand(1000, &sent)) seen = sent.torque[0] == mark;
    if (!seen) {
      state.SkipWithError("command datagram not seen within 1 s");
      break;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  ReportPercentiles(state, &us);
}
BENCHMARK(BM_LcmCommandToDatagram)->Iterations(3000)->UseRealTime();

// The bridge's own sample-to-command figure (its answer_latency_* status counters): robot_output_t published ->
// the motor command naming that sample received, with a stand-in controller answering every sample at once, the
// robot sending every 0.5 ms. One iteration is one robot sample.
void BM_SampleToCommandAnswer(benchmark::State& state) {
  testing::RobotPeer peer;
  BridgeThread bridge;
  csb::Lcm lcm(csb::channel::kDefaultLcmUrl);
  if (!peer.ok() || !bridge.ok() || !lcm.good()) {
    state.SkipWithError(kNeedsNamespace);
    return;
  }
  struct Answerer {
    lcm::LCM* lcm;
    void OnOutput(const lcm::ReceiveBuffer*, const std::string&, const csb::robot_output_t* msg) {
      csb::motor_command_t command{};
      command.utime = msg->utime;
      command.sample_seq = msg->seq;
      command.mode = csb::motor_command_t::MODE_TORQUE;
      lcm->publish(csb::channel::kMotorCommand, &command);
    }
  } answerer{&lcm};
  lcm.subscribe(csb::channel::kRobotOutput, &Answerer::OnOutput, &answerer);
  const CassieOut robot_state = testing::TypicalState();
  auto next = Clock::now();
  for (auto _ : state) {
    peer.SendState(robot_state);
    DrainPeer(&peer);
    next += std::chrono::microseconds(500);
    while (Clock::now() < next) lcm.handleTimeout(0);
  }
  const LatencySummary s = bridge.Stop().answer_latency();
  state.counters["answered"] = static_cast<double>(s.count);
  state.counters["p50_us"] = static_cast<double>(s.p50_us);
  state.counters["p90_us"] = static_cast<double>(s.p90_us);
  state.counters["p99_us"] = static_cast<double>(s.p99_us);
  state.counters["max_us"] = static_cast<double>(s.max_us);
}
BENCHMARK(BM_SampleToCommandAnswer)->Iterations(6000)->UseRealTime();

// With the controller silent: robot datagram in -> the held output's datagram out, the answer deadline included
// (HwBridgeTiming::answer_deadline_us, 300 us). It must stay well inside the robot's 500 us cycle.
void BM_StateToHeldDatagram(benchmark::State& state) {
  testing::RobotPeer peer;
  BridgeThread bridge;
  if (!peer.ok() || !bridge.ok()) {
    state.SkipWithError(kNeedsNamespace);
    return;
  }
  const CassieOut robot_state = testing::TypicalState();
  std::vector<double> us;
  for (auto _ : state) {
    DrainPeer(&peer);
    const auto t0 = Clock::now();
    peer.SendState(robot_state);
    CassieUserIn sent;
    if (!peer.ReceiveCommand(1000, &sent)) {
      state.SkipWithError("no datagram within 1 s");
      break;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // off the bridge's own 500 us schedule
  }
  ReportPercentiles(state, &us);
}
BENCHMARK(BM_StateToHeldDatagram)->Iterations(3000)->UseRealTime();

}  // namespace
}  // namespace csb::hw_bridge

BENCHMARK_MAIN();
