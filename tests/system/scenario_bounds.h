// The scenarios' bounds (tools/scenario/bounds.yaml), the table the campaigns judge with too (tools/sweep
// --randomize, csb_tools/bounds.py): a system test checks a run against its scenario's entry, each broken bound a
// failure that names the key, the value and the bound. The same rules as bounds.py: a dotted key reaches into
// lists (speed_steps.1.settle_time_s); a null or missing value fails; max, min, equals, max_key (below that key).
#pragma once

#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace csb {

inline YAML::Node BoundsLookup(const YAML::Node& metrics, const std::string& dotted) {
  YAML::Node node = YAML::Clone(metrics);
  size_t start = 0;
  while (start <= dotted.size()) {
    const size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node || node.IsNull()) return YAML::Node();
    if (node.IsSequence()) {
      const size_t i = static_cast<size_t>(std::stoul(part));
      if (i >= node.size()) return YAML::Node();
      node = YAML::Node(node[i]);
    } else if (node.IsMap()) {
      node = YAML::Node(node[part]);
    } else {
      return YAML::Node();
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

// Every bound of `scenario` in the table holds for `metrics`.
inline void ExpectWithinBounds(const YAML::Node& metrics, const std::string& scenario) {
  const YAML::Node table = YAML::LoadFile(CSB_BOUNDS_FILE);
  ASSERT_TRUE(table[scenario]) << CSB_BOUNDS_FILE << " has no bounds for " << scenario;
  for (const auto& entry : table[scenario]) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node bound = entry.second;
    const YAML::Node value = BoundsLookup(metrics, key);
    if (!value || value.IsNull()) {
      ADD_FAILURE() << scenario << ": " << key << " is null (not measured, or never inside its band)";
      continue;
    }
    if (bound["equals"]) {
      const std::string text = bound["equals"].as<std::string>();
      if (text == "false" || text == "true") {
        EXPECT_EQ(value.as<bool>(), bound["equals"].as<bool>()) << scenario << ": " << key;
      } else {
        EXPECT_EQ(value.as<double>(), bound["equals"].as<double>()) << scenario << ": " << key;
      }
    }
    if (bound["max"]) {
      EXPECT_LE(value.as<double>(), bound["max"].as<double>()) << scenario << ": " << key;
    }
    if (bound["min"]) {
      EXPECT_GE(value.as<double>(), bound["min"].as<double>()) << scenario << ": " << key;
    }
    if (bound["max_key"]) {
      const std::string other = bound["max_key"].as<std::string>();
      const YAML::Node limit = BoundsLookup(metrics, other);
      ASSERT_TRUE(limit && !limit.IsNull()) << scenario << ": " << other << " is null";
      EXPECT_LT(value.as<double>(), limit.as<double>()) << scenario << ": " << key << " below " << other;
    }
  }
}

}  // namespace csb
