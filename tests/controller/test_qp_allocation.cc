// Real-time property of the balance QP: building and solving it allocates nothing on the heap.
// Counts every operator new and malloc of the process while the counter is armed.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <vector>

#include "balance_qp_instances.h"
#include "csb/qp/active_set_qp.h"
#include "csb/qp/balance_qp_builder.h"

extern "C" void* __libc_malloc(size_t size);
extern "C" void* __libc_calloc(size_t count, size_t size);
extern "C" void* __libc_realloc(void* ptr, size_t size);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void Count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" void* malloc(size_t size) {
  Count();
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t count, size_t size) {
  Count();
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* ptr, size_t size) {
  Count();
  return __libc_realloc(ptr, size);
}
void* operator new(size_t size) {
  Count();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }

namespace csb::qp {
namespace {

// Arms the counter for its lifetime and reports how many allocations happened.
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(QpAllocation, CounterSeesAnAllocation) {
  long seen = 0;
  {
    AllocationCounter counter;
    std::vector<double>* v = new std::vector<double>(100);
    seen = counter.count();
    delete v;
  }
  EXPECT_GE(seen, 2);  // the vector object and its storage
  {
    AllocationCounter counter;
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(30, 30);  // Eigen allocates through malloc
    seen = counter.count();
    EXPECT_EQ(m.trace(), 30.0);
  }
  EXPECT_GE(seen, 1);
}

TEST(QpAllocation, ThousandsOfBuildsAndSolvesAllocateNothing) {
  const BalanceQpBuilder builder(testing::TeachingWeights());
  ActiveSetQp solver(kNumBalanceVariables, kNumBalanceGeneralRows);
  // Inputs prepared before counting: random ticks, then a smooth sequence that exercises the warm start.
  std::mt19937 rng(99);
  std::vector<BalanceQpInput> inputs;
  for (int k = 0; k < 3000; ++k) inputs.push_back(testing::RandomBalanceInput(&rng));
  const testing::BalanceTrajectory trajectory(3);
  for (int tick = 0; tick < 3000; ++tick) inputs.push_back(trajectory.At(tick));
  inputs[10].desired_wrench[0] = std::numeric_limits<double>::quiet_NaN();  // the rejection path too
  BalanceQp qp;
  Eigen::Matrix<double, kNumBalanceVariables, 1> x = Eigen::Matrix<double, kNumBalanceVariables, 1>::Zero();
  Eigen::VectorXd x_dynamic = Eigen::VectorXd::Zero(kNumBalanceVariables);

  long solved = 0;
  long allocations = 0;
  {
    AllocationCounter counter;
    for (const BalanceQpInput& input : inputs) {
      builder.Build(input, &qp);
      solved += solver.Solve(qp.hessian, qp.gradient, qp.rows, qp.row_lower, qp.row_upper, qp.lower, qp.upper, x) ==
                QpStatus::kSolved;
      solver.Solve(qp.hessian, qp.gradient, qp.rows, qp.row_lower, qp.row_upper, qp.lower, qp.upper, &x_dynamic);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(solved, static_cast<long>(inputs.size()) - 1);
}

}  // namespace
}  // namespace csb::qp
