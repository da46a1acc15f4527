// Benchmark of the controller's real-time path: one balance tick (kinematics, bias forces, wrench, QP build and
// solve) and one ride-planner update, on the standing state with sensor-like perturbations, 20000 ticks.
// Prints the median, p99 and worst times in microseconds (targets: QP p99 < 50 us, whole tick p99 < 100 us).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include <csb/controller/ride_planner.h>

#include "controller_fixture.h"

// The one command, stamped at 0, is fresh for the shipped 0.5 s operator timeout (1000 ticks).
constexpr int kFreshTicks = 1000;

int main() {
  csb::testing::ControllerFixture f;
  const std::string error = f.Load();
  if (!error.empty()) {
    std::fprintf(stderr, "bench_controller_tick: %s\n", error.c_str());
    return 1;
  }
  csb::controller::BalanceController balance(f.config, *f.model);
  csb::controller::RidePlanner ride(f.config.ride);
  const std::array<double, 2> hip_yaw = {0.0, 0.0};
  csb::controller::RideCommand cmd;
  cmd.ride = true;
  cmd.speed_loop = cmd.heading_loop = cmd.lean = true;
  cmd.desired_speed = 0.5;
  cmd.desired_heading = f.board.theta;
  ride.SetCommand(cmd, csb::controller::PathPoints{});

  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = 20000;
  std::vector<double> tick_us(n), iterations(n);
  csb::controller::BalanceReference ref;
  csb::controller::BalanceOutput out;
  csb::controller::RideDebug debug;
  for (int k = 0; k < n; ++k) {
    csb::controller::BalanceState s = f.state;
    for (int i = 0; i < csb::cassie_model::kNv; ++i) s.v[i] += 0.01 * noise(rng);
    for (int i = 7; i < csb::cassie_model::kNq; ++i) s.q[i] += 2e-4 * noise(rng);
    f.board.speed = 0.3;
    const auto start = std::chrono::steady_clock::now();
    ride.Update(k * 500, true, k < kFreshTicks, f.board, hip_yaw, &ref, &debug);
    balance.Compute(s, ref, &out);
    tick_us[k] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    iterations[k] = out.qp_iterations;
  }
  std::vector<double> sorted = tick_us;
  std::sort(sorted.begin(), sorted.end());
  double mean_iterations = 0;
  for (double it : iterations) mean_iterations += it / n;
  std::printf("controller tick (ride planner + balance law + QP), %d ticks:\n", n);
  std::printf("  median %.1f us   p99 %.1f us   worst %.1f us   mean QP active-set changes %.2f\n", sorted[n / 2],
              sorted[n * 99 / 100], sorted.back(), mean_iterations);
  return 0;
}
