#include "board_trajectory.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <lcm/lcm-cpp.hpp>

#include <csb/board_state_t.hpp>
#include <csb/channels.h>
#include <csb/ground_truth_t.hpp>

namespace csb::identify {
namespace {

using snakeboard::Vector6;

struct RawSample {
  int64_t utime;
  Vector6 q = Vector6::Zero(), qd = Vector6::Zero();
};

bool Decode(const lcm::LogEvent& event, bool truth, RawSample* out) {
  if (truth) {
    ground_truth_t m;
    if (m.decode(event.data, 0, event.datalen) < 0) return false;
    out->utime = m.utime;
    for (int i = 0; i < 6; ++i) {
      out->q[i] = m.board_planar[i];
      out->qd[i] = m.board_planar_rate[i];
    }
    return true;
  }
  board_state_t m{};
  if (m.decode(event.data, 0, event.datalen) < 0) return false;
  out->utime = m.utime;
  const double q[6] = {m.x, m.y, m.theta, m.psi, m.phi_b, m.phi_f};
  const double qd[6] = {m.xd, m.yd, m.thetad, m.psid, m.phi_bd, m.phi_fd};
  out->q = Vector6(q);
  out->qd = Vector6(qd);
  return true;
}

bool Finite(const RawSample& s) { return s.q.allFinite() && s.qd.allFinite(); }

// Every angle (theta and the three shapes) made continuous across the +-pi cut.
void Unwrap(std::vector<Vector6>* q) {
  for (size_t k = 1; k < q->size(); ++k) {
    for (int i = 2; i < 6; ++i) {
      const double step = (*q)[k][i] - (*q)[k - 1][i];
      (*q)[k][i] -= 2 * M_PI * std::round(step / (2 * M_PI));
    }
  }
}

std::string ChannelList(const std::map<std::string, int>& counts) {
  std::ostringstream out;
  for (const auto& [name, n] : counts) out << (out.tellp() > 0 ? ", " : "") << name << " (" << n << ")";
  return out.str();
}

}  // namespace

void BoardTrajectory::At(double time, Vector6* q_out, Vector6* qd_out) const {
  if (time <= t.front()) {
    *q_out = q.front(), *qd_out = qd.front();
    return;
  }
  if (time >= t.back()) {
    *q_out = q.back(), *qd_out = qd.back();
    return;
  }
  const size_t hi = std::upper_bound(t.begin(), t.end(), time) - t.begin();
  const size_t lo = hi - 1;
  const double w = (time - t[lo]) / (t[hi] - t[lo]);
  *q_out = (1 - w) * q[lo] + w * q[hi];
  *qd_out = (1 - w) * qd[lo] + w * qd[hi];
}

std::string ReadBoardTrajectory(const std::string& path, BoardSource source, double sample_period,
                                BoardTrajectory* out) {
  if (!std::ifstream(path)) return "cannot read '" + path + "'";
  lcm::LogFile log(path, "r");
  if (!log.good()) return "cannot open '" + path + "' as an lcm-logger log";

  std::map<std::string, int> counts;
  std::vector<RawSample> truth, estimate;
  int undecodable = 0;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    ++counts[e->channel];
    const bool is_truth = e->channel == channel::kGroundTruth;
    if (!is_truth && e->channel != channel::kBoardState) continue;
    RawSample s;
    if (!Decode(*e, is_truth, &s) || !Finite(s)) {
      ++undecodable;
      continue;
    }
    (is_truth ? truth : estimate).push_back(s);
  }
  if (counts.empty()) return "'" + path + "' holds no lcm-logger events (empty, or not an lcm-logger log)";

  const bool use_truth = source == BoardSource::kGroundTruth || (source == BoardSource::kAuto && !truth.empty());
  const std::vector<RawSample>& raw = use_truth ? truth : estimate;
  const std::string channel = use_truth ? channel::kGroundTruth : channel::kBoardState;
  if (raw.size() < 2) {
    return "'" + path + "' has " + std::to_string(raw.size()) + " usable " + channel + " messages (" +
           std::to_string(undecodable) + " undecodable); channels present: " + ChannelList(counts);
  }

  *out = BoardTrajectory{};
  out->channel = channel;
  const int64_t t0 = raw.front().utime;
  double next = 0.0;
  for (const RawSample& s : raw) {
    const double t = (s.utime - t0) * 1e-6;
    if (t + 1e-9 < next || (!out->t.empty() && t <= out->t.back())) continue;
    out->t.push_back(t);
    out->q.push_back(s.q);
    out->qd.push_back(s.qd);
    next = t + sample_period;
  }
  Unwrap(&out->q);
  if (out->size() < 2) return "'" + path + "': " + channel + " messages span no time";
  return "";
}

}  // namespace csb::identify
