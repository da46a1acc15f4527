// Operator commands waiting for the message time they carry. A command takes effect at the first tick whose state
// is at or after its time, not when it happens to arrive: in lockstep simulation the arrival of the operator's
// message relative to the robot states depends on the machine's load, its stamp does not. An operator that stamps
// its commands a little ahead of the state it saw (the scenario runner, tools/mission) gets them taken at the
// same sample in every run; one that stamps them with the state's time (the radio, teleop) gets them at the next
// tick, as before. Fixed storage: a full store makes room by dropping the oldest held command.
#pragma once

#include <array>
#include <cstdint>

#include <csb/operator_command_t.hpp>

namespace csb::controller {

class HeldOperatorCommands {
 public:
  static constexpr int kCapacity = 8;

  // Holds the command until its time. False when the store was full and the oldest held command was dropped for it.
  bool Hold(const operator_command_t& command);

  // Calls take(command) for every held command due at message time utime (its time <= utime), and for every one
  // stamped more than horizon_us after it (to be refused: no operator is that far ahead), in the order they
  // arrived, and lets them go. Nothing is copied or allocated.
  template <typename Take>
  void TakeDue(int64_t utime, double horizon_us, Take&& take) {
    while (true) {
      const int slot = OldestDue(utime, horizon_us);
      if (slot < 0) return;
      take(static_cast<const operator_command_t&>(slots_[slot].command));
      slots_[slot].held = false;
    }
  }

  int size() const;

 private:
  int OldestDue(int64_t utime, double horizon_us) const;
  int OldestHeld() const;

  struct Slot {
    operator_command_t command{};
    int64_t arrival = 0;
    bool held = false;
  };
  std::array<Slot, kCapacity> slots_{};
  int64_t arrivals_ = 0;
};

}  // namespace csb::controller
