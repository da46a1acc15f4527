#include "csb/robot_emulator/radio_schedule.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace csb::robot_emulator {
namespace {

bool ParseNumber(const std::string& text, double* value) {
  std::istringstream in(text);
  in >> *value;
  return !in.fail() && in.eof() && std::isfinite(*value);
}

}  // namespace

RadioState DefaultRadio() {
  RadioState r;
  r.channel.fill(0.0f);
  r.channel[8] = 1.0f;
  r.signal_good = true;
  return r;
}

std::optional<std::vector<RadioChange>> ParseRadioChanges(const std::string& text, std::string* error) {
  const size_t colon = text.find(':');
  double at = 0;
  if (colon == std::string::npos || !ParseNumber(text.substr(0, colon), &at) || at < 0) {
    *error = "radio change '" + text + "': expected T:CH=V[,CH=V...] with T >= 0 seconds";
    return std::nullopt;
  }
  std::vector<RadioChange> changes;
  std::istringstream items(text.substr(colon + 1));
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t eq = item.find('=');
    double channel = 0, value = 0;
    const std::string name = eq == std::string::npos ? "" : item.substr(0, eq);
    const bool is_signal = name == "signal";
    if (eq == std::string::npos || !ParseNumber(item.substr(eq + 1), &value) ||
        (!is_signal && (!ParseNumber(name, &channel) || channel != std::floor(channel)))) {
      *error = "radio change '" + text + "': '" + item + "' is not CH=V";
      return std::nullopt;
    }
    if (!is_signal && (channel < 0 || channel >= kRadioChannels)) {
      *error = "radio change '" + text + "': channel " + name + " is not in 0..15";
      return std::nullopt;
    }
    if (value < -1 || value > 1) {
      *error = "radio change '" + text + "': value " + item.substr(eq + 1) + " is not in [-1, 1]";
      return std::nullopt;
    }
    changes.push_back({at, is_signal ? kRadioSignalChannel : static_cast<int>(channel), static_cast<float>(value)});
  }
  if (changes.empty()) {
    *error = "radio change '" + text + "': no channel given";
    return std::nullopt;
  }
  return changes;
}

RadioSchedule::RadioSchedule(RadioState initial, std::vector<RadioChange> changes)
    : state_(initial), changes_(std::move(changes)) {
  std::stable_sort(changes_.begin(), changes_.end(),
                   [](const RadioChange& a, const RadioChange& b) { return a.after_release_s < b.after_release_s; });
}

const RadioState& RadioSchedule::At(double since_release_s) {
  while (next_ < changes_.size() && since_release_s >= changes_[next_].after_release_s) {
    const RadioChange& c = changes_[next_++];
    if (c.channel == kRadioSignalChannel) {
      state_.signal_good = c.value >= 0.5f;
    } else {
      state_.channel[c.channel] = c.value;
    }
  }
  return state_;
}

}  // namespace csb::robot_emulator
