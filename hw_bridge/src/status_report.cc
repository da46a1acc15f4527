#include "csb/hw_bridge/status_report.h"

#include <string>

#include "csb/hw_bridge/hw_bridge.h"

namespace csb::hw_bridge {
namespace {

// The counters in the order they are registered and set: one list, so that the two cannot drift apart.
template <class Visit>
void ForEachCounter(const StatusInputs& in, Visit&& visit) {
  visit("robot_outputs", in.bridge.robot_outputs);
  visit("invalid_robot_packets", in.bridge.invalid_robot_packets);
  visit("command_sends", in.bridge.command_sends);
  visit("period_sends", in.bridge.period_sends);
  visit("late_periods", in.bridge.late_periods);
  visit("late_answers", in.bridge.late_answers);
  visit("late_commands", in.bridge.late_commands);
  visit("lcm_errors", in.bridge.lcm_errors);

  visit("answer_latency_count", in.answer_latency.count);
  visit("answer_latency_p50_us", in.answer_latency.p50_us);
  visit("answer_latency_p90_us", in.answer_latency.p90_us);
  visit("answer_latency_p99_us", in.answer_latency.p99_us);
  visit("answer_latency_max_us", in.answer_latency.max_us);
  visit("transport_delay_us", in.transport_delay_us);

  visit("udp_datagrams", in.udp.datagrams);
  visit("udp_kept", in.udp.kept);
  visit("udp_superseded", in.udp.superseded);
  visit("udp_wrong_size", in.udp.wrong_size);
  visit("udp_foreign_sender", in.udp.foreign_sender);
  visit("udp_send_errors", in.udp.send_errors);

  visit("seq_received", in.sequence.received);
  visit("seq_lost", in.sequence.lost);
  visit("seq_repeated_or_reordered", in.sequence.repeated_or_reordered);
  visit("seq_last_delay", in.sequence.last_delay);
  visit("seq_max_delay", in.sequence.max_delay);

  visit("commands", in.supervisor.commands);
  visit("invalid_commands", in.supervisor.invalid_commands);
  visit("reordered_commands", in.supervisor.reordered_commands);
  visit("clamped_torques", in.supervisor.clamped_torques);
  visit("non_finite_outputs", in.supervisor.non_finite_outputs);
  visit("supervisor_transitions", in.supervisor.transitions);
  static const std::array<std::string, kNumSupervisorModes> entered = [] {
    std::array<std::string, kNumSupervisorModes> names;
    for (int m = 0; m < kNumSupervisorModes; ++m)
      names[m] = std::string("entered_") + SupervisorModeName(static_cast<SupervisorMode>(m));
    return names;
  }();
  for (int m = 0; m < kNumSupervisorModes; ++m) visit(entered[m].c_str(), in.supervisor.entered[m]);

  visit("board_samples", in.bridge.board_samples);
  visit("can_frames", in.board.frames);
  visit("can_bad_checksum", in.board.bad_checksum);
  visit("can_wrong_length", in.board.wrong_length);
  visit("can_unknown_id", in.board.unknown_id);
  visit("can_skipped_counter", in.board.skipped_counter);
  visit("can_incomplete_sets", in.board.incomplete_sets);
  visit("can_short_reads", in.can.short_reads);
}

const char* DetailOf(SupervisorMode mode, bool robot_live, bool board_attached) {
  // Every combination spelt out once, so that publishing never builds a string.
  static const std::array<std::array<std::string, 4>, kNumSupervisorModes> details = [] {
    std::array<std::array<std::string, 4>, kNumSupervisorModes> d;
    for (int m = 0; m < kNumSupervisorModes; ++m) {
      for (int k = 0; k < 4; ++k) {
        d[m][k] = std::string("supervisor ") + SupervisorModeName(static_cast<SupervisorMode>(m)) +
                  ((k & 1) ? "" : ", no robot packets") + ((k & 2) ? "" : ", no board");
      }
    }
    return d;
  }();
  return details[static_cast<int>(mode)][(robot_live ? 1 : 0) + (board_attached ? 2 : 0)].c_str();
}

}  // namespace

int8_t BridgeStatusState(SupervisorMode mode, bool robot_live) {
  using S = csb::process_status_t;
  if (!robot_live) return S::STATE_STALE_INPUT;
  switch (mode) {
    case SupervisorMode::kCommand: return S::STATE_OK;
    case SupervisorMode::kNoCommand:
    case SupervisorMode::kCommandTimeout: return S::STATE_STALE_INPUT;
    case SupervisorMode::kVelocityTrip: return S::STATE_FAULT;
    default: return S::STATE_DAMPING;
  }
}

int BridgeStatus::Register(const char* name) { return publisher_.AddCounter(name); }

BridgeStatus::BridgeStatus(lcm::LCM* lcm) : publisher_(lcm, "hw_bridge") {
  const HwBridgeCounters bridge{};
  const UdpCounters udp{};
  const SequenceStats sequence{};
  const SupervisorCounters supervisor{};
  const BoardCanCounters board{};
  const StatusInputs none{bridge, udp, sequence, supervisor, SupervisorMode::kSafeTorqueOff, board, {}, {},
                          false, false};
  ForEachCounter(none, [this](const char* name, auto) { index_[registered_++] = Register(name); });
}

void BridgeStatus::Publish(const StatusInputs& in, int64_t now_us) {
  int k = 0;
  ForEachCounter(in, [&](const char*, auto value) { publisher_.Set(index_[k++], static_cast<int64_t>(value)); });
  publisher_.SetState(BridgeStatusState(in.mode, in.robot_live), DetailOf(in.mode, in.robot_live, in.board_attached));
  publisher_.MaybePublish(now_us, 0, true);
}

}  // namespace csb::hw_bridge
