// Small JSON writers for the scenario report: optional values are written as null, never as a sentinel number.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace csb::scenario {

inline void WriteJson(std::ostream& o, double v) { o << v; }
inline void WriteJson(std::ostream& o, int v) { o << v; }
inline void WriteJson(std::ostream& o, int64_t v) { o << v; }
inline void WriteJson(std::ostream& o, bool v) { o << (v ? "true" : "false"); }
inline void WriteJson(std::ostream& o, const std::string& v) {
  o << '"';
  for (char c : v) {
    if (c == '"' || c == '\\') o << '\\';
    o << c;
  }
  o << '"';
}
template <typename T>
void WriteJson(std::ostream& o, const std::optional<T>& v) {
  if (v) WriteJson(o, *v);
  else o << "null";
}
template <typename T, size_t N>
void WriteJson(std::ostream& o, const std::array<T, N>& a);
template <typename T>
void WriteJson(std::ostream& o, const std::vector<T>& v);

// A list of values as a JSON array, each written by its WriteJson (lists of lists included).
template <typename Range>
void WriteJsonList(std::ostream& o, const Range& items) {
  o << "[";
  bool first = true;
  for (const auto& item : items) {
    if (!first) o << ", ";
    first = false;
    WriteJson(o, item);
  }
  o << "]";
}
template <typename T, size_t N>
void WriteJson(std::ostream& o, const std::array<T, N>& a) { WriteJsonList(o, a); }
template <typename T>
void WriteJson(std::ostream& o, const std::vector<T>& v) { WriteJsonList(o, v); }

}  // namespace csb::scenario
