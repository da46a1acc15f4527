#include "csb/yaml_file.h"

#include <cstdio>
#include <utility>

namespace csb {

YamlFile YamlFile::Load(const std::string& path) {
  try {
    return YamlFile(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, "", "cannot read the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", std::string("not valid YAML: ") + e.what());
  }
}

YamlFile YamlFile::Parse(const std::string& text, const std::string& source) {
  try {
    return YamlFile(YAML::Load(text), source);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, "", std::string("not valid YAML: ") + e.what());
  }
}

YamlFile::YamlFile(const YAML::Node& root, std::string source) : root_(root), source_(std::move(source)) {}

bool YamlFile::Find(const std::string& key, YAML::Node* out) const {
  // Walks the dotted key with reset(), which rebinds a node; assigning one node to another would write into the tree.
  YAML::Node node;
  node.reset(root_);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node.IsMap()) return false;
    const YAML::Node child = static_cast<const YAML::Node&>(node)[part];
    if (!child) return false;
    node.reset(child);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  out->reset(node);
  return true;
}

bool YamlFile::Has(const std::string& key) const {
  YAML::Node node;
  return Find(key, &node);
}

YAML::Node YamlFile::Node(const std::string& key) const {
  YAML::Node node;
  if (!Find(key, &node)) Fail(key, "missing");
  return node;
}

YAML::Node YamlFile::Section(const std::string& key) const {
  const YAML::Node node = Node(key);
  if (!node.IsMap()) Fail(key, "must be a map of keys to values");
  return node;
}

std::string YamlFile::ReadNumber(const YAML::Node& node, double* value) {
  if (!node.IsScalar()) return "not a number";
  try {
    *value = node.as<double>();
  } catch (const YAML::Exception&) {
    return "not a number";
  }
  if (!std::isfinite(*value)) return "not finite";
  return "";
}

double YamlFile::Number(const std::string& key) const {
  double value = 0;
  const std::string why = ReadNumber(Node(key), &value);
  if (!why.empty()) Fail(key, why);
  return value;
}

double YamlFile::Number(const std::string& key, double min, double max) const {
  const double value = Number(key);
  if (value < min || value > max) Fail(key, "must be in [" + FormatNumber(min) + ", " + FormatNumber(max) + "]");
  return value;
}

double YamlFile::AtLeast(const std::string& key, double min) const {
  const double value = Number(key);
  if (value < min) Fail(key, "must be >= " + FormatNumber(min));
  return value;
}

double YamlFile::Positive(const std::string& key) const {
  const double value = Number(key);
  if (value <= 0) Fail(key, "must be > 0");
  return value;
}

int YamlFile::Integer(const std::string& key, int min, int max) const {
  // The bounds come before the conversion, which is undefined outside int's range.
  const double value = Number(key);
  if (value < min || value > max || value != std::floor(value))
    Fail(key, "must be a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return static_cast<int>(value);
}

bool YamlFile::Bool(const std::string& key) const {
  const YAML::Node node = Node(key);
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) Fail(key, "must be true or false");
  return value;
}

std::string YamlFile::String(const std::string& key) const {
  const YAML::Node node = Node(key);
  if (!node.IsScalar()) Fail(key, "must be a string");
  return node.Scalar();
}

void YamlFile::Fail(const std::string& key, const std::string& reason) const {
  throw ConfigError(source_, key, reason);
}

std::string YamlFile::FormatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace csb
