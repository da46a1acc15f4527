// RobotEmulator::SummaryJson: the run's counters, the robot's input transitions and the pelvis height, written once
// at the end of a run (it allocates; never called from the cycle).
#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <string>

#include "csb/robot_emulator/robot_emulator.h"

namespace csb::robot_emulator {
namespace {

void Append(std::string* out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void Append(std::string* out, const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  *out += buffer;
}

}  // namespace

std::string RobotEmulator::SummaryJson() const {
  const hw_bridge::UdpCounters& udp = udp_.counters();
  const hw_bridge::SequenceStats& seq = header_.stats();
  const InputGateCounters& gate = gate_.counters();
  std::string s = "{\n";
  Append(&s, "  \"cycles\": %" PRIu64 ",\n  \"late_cycles\": %" PRIu64 ",\n  \"max_late_us\": %" PRId64 ",\n",
         counters_.cycles, counters_.late_cycles, counters_.max_late_us);
  Append(&s, "  \"simulated_s\": %.4f,\n  \"mujoco_warnings\": %" PRId64 ",\n", sim_->time(), sim_->warning_count());
  Append(&s, "  \"commands\": %" PRIu64 ",\n  \"non_finite_commands\": %" PRIu64 ",\n  \"replies\": %" PRIu64 ",\n",
         gate.commands, gate.non_finite_commands, counters_.replies);
  Append(&s, "  \"cycles_with_command\": %" PRIu64 ",\n", counters_.cycles_with_command);
  Append(&s, "  \"drive_clamps\": %" PRIu64 ",\n", counters_.drive_clamps);
  Append(&s,
         "  \"udp\": {\"datagrams\": %" PRIu64 ", \"kept\": %" PRIu64 ", \"superseded\": %" PRIu64
         ", \"wrong_size\": %" PRIu64 ", \"foreign_sender\": %" PRIu64 ", \"send_errors\": %" PRIu64 "},\n",
         udp.datagrams, udp.kept, udp.superseded, udp.wrong_size, udp.foreign_sender, udp.send_errors);
  Append(&s,
         "  \"sequence\": {\"received\": %" PRIu64 ", \"lost\": %" PRIu64 ", \"repeated_or_reordered\": %" PRIu64
         ", \"max_delay\": %d},\n",
         seq.received, seq.lost, seq.repeated_or_reordered, seq.max_delay);
  const BoardSinkCounters board = board_ ? board_->counters() : BoardSinkCounters{};
  Append(&s,
         "  \"board\": {\"attached\": %s, \"samples\": %" PRIu64 ", \"frames_written\": %" PRIu64
         ", \"frames_without_peer\": %" PRIu64 ", \"frames_dropped_busy\": %" PRIu64 ", \"write_errors\": %" PRIu64
         ", \"peers_accepted\": %" PRIu64 ", \"peers_lost\": %" PRIu64 "},\n",
         board_ ? "true" : "false", counters_.board_samples, board.frames_written, board.frames_without_peer,
         board.frames_dropped_busy, board.write_errors, board.peers_accepted, board.peers_lost);
  Append(&s, "  \"first_command_us\": %" PRId64 ",\n  \"release_us\": %" PRId64 ",\n", first_command_us_, release_us_);
  Append(&s, "  \"pelvis_height\": {\"at_release\": %.5f, \"min\": %.5f, \"max\": %.5f},\n", release_pelvis_z_,
         min_pelvis_z_, max_pelvis_z_);
  Append(&s, "  \"command_timeouts\": %" PRIu64 ",\n  \"input_transitions\": [", gate.timeouts);
  for (size_t i = 0; i < gate_.transition_count(); ++i) {
    const InputTransition& t = gate_.transition(i);
    Append(&s, "%s{\"time_us\": %" PRId64 ", \"state\": \"%s\"}", i ? ", " : "", t.time_us, InputStateName(t.state));
  }
  Append(&s, "],\n  \"input_transitions_not_recorded\": %" PRIu64 ",\n", gate.transitions_not_recorded);
  Append(&s, "  \"trace_rows\": %zu,\n  \"trace_dropped\": %" PRIu64 "\n}\n", trace_.size(), trace_.dropped());
  return s;
}

}  // namespace csb::robot_emulator
