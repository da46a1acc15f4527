// The controller's real-time path does not touch the heap in steady state: counts every heap request (operator new
// and malloc, which Eigen's dynamic storage uses) during thousands of ticks of the ride planner and the balance law
// on a realistic state.
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "heap_request_counter.h"

#include <csb/controller/ride_planner.h>

#include "controller_fixture.h"


namespace csb {
namespace {

// The one command, stamped at 0, is fresh for the shipped 0.5 s operator timeout (1000 ticks): the riding path and,
// after it, the standing one are both ticked.
constexpr int kFreshTicks = 1000;

TEST(ControllerRealTime, TicksDoNotAllocate) {
  testing::ControllerFixture f;
  ASSERT_EQ(f.Load(), "");
  controller::BalanceController balance(f.config, *f.model);
  controller::RidePlanner ride(f.config.ride);
  const std::array<double, 2> hip_yaw = {0.0, 0.0};
  controller::RideCommand cmd;
  cmd.ride = true;
  cmd.speed_loop = cmd.heading_loop = cmd.lateral_loop = cmd.lean = true;
  cmd.desired_speed = 0.5;
  cmd.desired_heading = f.board.theta;
  ride.SetCommand(cmd, controller::PathPoints{});
  controller::BalanceReference ref;
  controller::BalanceOutput out;
  controller::RideDebug debug;
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.01);
  // Warm-up ticks may size buffers once.
  for (int k = 0; k < 10; ++k) {
    ride.Update(k * 500, true, k < kFreshTicks, f.board, hip_yaw, &ref, &debug);
    balance.Compute(f.state, ref, &out);
  }
  const long before = csb::testing::HeapRequests();
  for (int k = 10; k < 5010; ++k) {
    controller::BalanceState s = f.state;
    for (int i = 0; i < cassie_model::kNv; ++i) s.v[i] += noise(rng);
    f.board.speed = 0.3 + noise(rng);
    ride.Update(k * 500, true, k < kFreshTicks, f.board, hip_yaw, &ref, &debug);
    balance.Compute(s, ref, &out);
  }
  EXPECT_EQ(csb::testing::HeapRequests() - before, 0);
  EXPECT_TRUE(csb::testing::CounterSeesNewAndMalloc()) << "the counter is blind: this check could not fail";
  EXPECT_EQ(out.qp_status, qp::QpStatus::kSolved);
}

}  // namespace
}  // namespace csb
