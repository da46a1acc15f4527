// The controller's safety monitor on an arbitrary robot_state_t stream (decoded from the input, one message per
// 2-byte length prefix, time advancing by a byte each). A state may be acted on (kOk) only when it is finite and
// its pelvis is within the tilt envelope, measured here on the quaternion rescaled first, so that no overflow
// can make a tilted pelvis look upright.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <csb/robot_state_t.hpp>

#include "check.h"
#include "csb/controller/lcm_adapters.h"
#include "csb/controller/safety_monitor.h"
#include "fuzz_input.h"

namespace {

constexpr double kMaxTilt = 0.5;  // rad

double ReferenceTilt(const double* q) {
  double scale = 0;
  for (int i = 0; i < 4; ++i) scale = std::max(scale, std::abs(q[i]));
  if (!(scale > 0)) return M_PI;
  double u[4], n2 = 0;
  for (int i = 0; i < 4; ++i) {
    u[i] = q[i] / scale;
    n2 += u[i] * u[i];
  }
  const double czz = 1.0 - 2.0 * (u[1] * u[1] + u[2] * u[2]) / n2;
  return std::acos(std::clamp(czz, -1.0, 1.0));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  csb::fuzz::FuzzInput in(data, size);
  csb::controller::SafetySettings settings{20.0, kMaxTilt, 4.0};
  csb::controller::SafetyMonitor monitor(settings);
  int64_t now = 0;
  while (!in.empty()) {
    now += in.Take<uint8_t>() * 100;
    const size_t length = in.Take<uint16_t>();
    std::vector<uint8_t> bytes(std::min(length, in.remaining()));
    in.Bytes(bytes.data(), bytes.size());
    csb::robot_state_t state;
    if (state.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) {
      CSB_FUZZ_CHECK(monitor.CheckIdle(now) != csb::controller::SafetyVerdict::kNonFinite);
      continue;
    }
    csb::controller::BalanceState balance_state;
    csb::controller::FromMessage(state, &balance_state);
    const bool was_tripped = monitor.tilt_tripped();
    const csb::controller::SafetyVerdict verdict = monitor.CheckState(balance_state, now);
    if (verdict == csb::controller::SafetyVerdict::kOk) {
      CSB_FUZZ_CHECK(csb::controller::StateIsFinite(balance_state));
      CSB_FUZZ_CHECK(!was_tripped);
      const double* q = state.pelvis_orientation;
      if (!(ReferenceTilt(q) <= kMaxTilt + 1e-9))
        std::fprintf(stderr, "q = [%g %g %g %g], tilt %g rad, read as %g rad\n", q[0], q[1], q[2], q[3],
                     ReferenceTilt(q), csb::controller::PelvisTilt(q));
      CSB_FUZZ_CHECK(ReferenceTilt(q) <= kMaxTilt + 1e-9);
    }
    if (was_tripped) CSB_FUZZ_CHECK(monitor.tilt_tripped());  // latched
  }
  return 0;
}
