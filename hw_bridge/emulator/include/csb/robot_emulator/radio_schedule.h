// The emulated robot's radio: its 16 channels and its two link flags, as the operator's transmitter would set them,
// changed at given times after the robot leaves the gantry (so that a test can ride for 30 s, then flip the mode
// switch). Parsed from flags before the run; Apply only walks a preallocated list.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace csb::robot_emulator {

inline constexpr int kRadioChannels = 16;
inline constexpr int kRadioSignalChannel = -1;  // the change is to the radio link (both flags): 1 up, 0 lost

struct RadioState {
  std::array<float, kRadioChannels> channel{};
  bool signal_good = true;
};

struct RadioChange {
  double after_release_s = 0;
  int channel = 0;  // 0..15, or kRadioSignalChannel
  float value = 0;
};

// The transmitter at rest: sticks and knobs centred, switches at their first position, safe-torque-off released
// (channel 8 at 1: the robot's drives enabled), link up.
RadioState DefaultRadio();

// "T:CH=V[,CH=V...]" (CH a channel number or "signal"), e.g. "0:6=1,0=0.5" or "30:6=0". std::nullopt with the
// reason in *error for a malformed text, a channel outside 0..15, a value outside [-1, 1] or a negative time.
std::optional<std::vector<RadioChange>> ParseRadioChanges(const std::string& text, std::string* error);

class RadioSchedule {
 public:
  RadioSchedule() = default;
  RadioSchedule(RadioState initial, std::vector<RadioChange> changes);  // changes sorted here by time

  // The radio at `since_release_s` seconds after the release (negative: still on the gantry).
  const RadioState& At(double since_release_s);

 private:
  RadioState state_ = DefaultRadio();
  std::vector<RadioChange> changes_;
  size_t next_ = 0;
};

}  // namespace csb::robot_emulator
