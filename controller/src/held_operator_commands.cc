#include "csb/controller/held_operator_commands.h"

namespace csb::controller {

bool HeldOperatorCommands::Hold(const operator_command_t& command) {
  int slot = -1;
  for (int i = 0; i < kCapacity && slot < 0; ++i)
    if (!slots_[i].held) slot = i;
  const bool room = slot >= 0;
  if (!room) slot = OldestHeld();  // a flood of commands for later: the newest ones are what the operator wants
  slots_[slot].command = command;
  slots_[slot].arrival = arrivals_++;
  slots_[slot].held = true;
  return room;
}

int HeldOperatorCommands::OldestDue(int64_t utime, double horizon_us) const {
  int oldest = -1;
  for (int i = 0; i < kCapacity; ++i) {
    const Slot& s = slots_[i];
    // In double: message times come from the network and may be anything.
    const double ahead_us = static_cast<double>(s.command.utime) - static_cast<double>(utime);
    const bool due = ahead_us <= 0.0 || ahead_us > horizon_us;
    if (s.held && due && (oldest < 0 || s.arrival < slots_[oldest].arrival)) oldest = i;
  }
  return oldest;
}

int HeldOperatorCommands::OldestHeld() const {
  int oldest = -1;
  for (int i = 0; i < kCapacity; ++i)
    if (slots_[i].held && (oldest < 0 || slots_[i].arrival < slots_[oldest].arrival)) oldest = i;
  return oldest;
}

int HeldOperatorCommands::size() const {
  int n = 0;
  for (const Slot& s : slots_) n += s.held ? 1 : 0;
  return n;
}

}  // namespace csb::controller
