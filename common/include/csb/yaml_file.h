// The one reader of the processes' YAML config files. Every value is looked up by its dotted key and checked as it
// is read; the first problem throws ConfigError naming the file, the key and the reason.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

#include "csb/config_error.h"

namespace csb {

class YamlFile {
 public:
  // Reads and parses the file at `path`: "PATH: cannot read the file", "PATH: not valid YAML: ...".
  static YamlFile Load(const std::string& path);
  // Parses `text`; `source` names it in errors as the path would.
  static YamlFile Parse(const std::string& text, const std::string& source);

  YamlFile(const YAML::Node& root, std::string source);

  const std::string& source() const { return source_; }
  const YAML::Node& root() const { return root_; }

  bool Has(const std::string& key) const;
  YAML::Node Node(const std::string& key) const;     // "missing"
  YAML::Node Section(const std::string& key) const;  // a map: "missing", "must be a map of keys to values"
  double Number(const std::string& key) const;       // "missing", "not a number", "not finite"
  double Number(const std::string& key, double min, double max) const;  // also "must be in [MIN, MAX]"
  double AtLeast(const std::string& key, double min) const;             // also "must be >= MIN"
  double Positive(const std::string& key) const;                        // also "must be > 0"
  int Integer(const std::string& key, int min, int max) const;          // also "must be a whole number in [MIN, MAX]"
  bool Bool(const std::string& key) const;                              // "must be true or false"
  std::string String(const std::string& key) const;                     // "must be a string"
  // A list of exactly N numbers, each >= min: "must be a list of N numbers", "must be a list of N numbers >= MIN".
  template <std::size_t N>
  std::array<double, N> Numbers(const std::string& key, double min = -INFINITY) const;

  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const;

  // A bound as the errors print it: 0.001, 15, 1e-12.
  static std::string FormatNumber(double v);

 private:
  // The node at the dotted `key`, if there is one.
  bool Find(const std::string& key, YAML::Node* out) const;
  // The number in `node`, or why not (an empty string when it is one).
  static std::string ReadNumber(const YAML::Node& node, double* value);

  YAML::Node root_;
  std::string source_;
};

template <std::size_t N>
std::array<double, N> YamlFile::Numbers(const std::string& key, double min) const {
  const YAML::Node node = Node(key);
  const std::string shape = "must be a list of " + std::to_string(N) + " numbers";
  if (!node.IsSequence() || node.size() != N) Fail(key, shape);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!ReadNumber(node[i], &out[i]).empty()) Fail(key, shape);
    if (out[i] < min) Fail(key, shape + " >= " + FormatNumber(min));
  }
  return out;
}

}  // namespace csb
