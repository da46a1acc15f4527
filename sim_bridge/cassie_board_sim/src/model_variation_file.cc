#include "csb/cassie_board_sim/model_variation_file.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <csb/config_error.h>
#include <csb/yaml_file.h>

namespace csb {
namespace {

const std::set<std::string>& Keys() {
  static const std::set<std::string> keys = {
      "seed",         "body_mass_scale", "pelvis_com_offset",  "motor_torque_scale",   "joint_damping_scale",
      "joint_friction_scale", "spring_stiffness_scale", "pad_friction", "board_mass", "pad_offset",
      "rolling_resistance", "gyro_bias", "motor_encoder_offset", "joint_encoder_offset", "transport_delay",
      "slope", "binding_strength"};
  return keys;
}

template <size_t N>
void ReadList(const YamlFile& f, const char* key, std::array<double, N>* out) {
  if (f.Has(key)) *out = f.Numbers<N>(key);
}

std::string G(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

template <size_t N>
std::string List(const std::array<double, N>& a) {
  std::string s = "[";
  for (size_t i = 0; i < N; ++i) s += (i ? ", " : "") + G(a[i]);
  return s + "]";
}

// The values `v` sets, as (key, YAML/JSON flow text) pairs in the file's order. The flow forms of lists and
// numbers are valid in both.
std::vector<std::pair<std::string, std::string>> Entries(const ModelVariation& v, bool json) {
  std::vector<std::pair<std::string, std::string>> e;
  if (!v.body_mass_scale.empty()) {
    std::string map = "{";
    for (size_t i = 0; i < v.body_mass_scale.size(); ++i) {
      const std::string& name = v.body_mass_scale[i].first;
      map += (i ? ", " : "") + (json ? "\"" + name + "\"" : name) + ": " + G(v.body_mass_scale[i].second);
    }
    e.emplace_back("body_mass_scale", map + "}");
  }
  e.emplace_back("pelvis_com_offset", List(v.pelvis_com_offset));
  e.emplace_back("motor_torque_scale", List(v.motor_torque_scale));
  e.emplace_back("joint_damping_scale", G(v.joint_damping_scale));
  e.emplace_back("joint_friction_scale", G(v.joint_friction_scale));
  e.emplace_back("spring_stiffness_scale", G(v.spring_stiffness_scale));
  if (!(v.pad_friction < 0)) e.emplace_back("pad_friction", G(v.pad_friction));
  if (!(v.board_mass < 0)) e.emplace_back("board_mass", G(v.board_mass));
  e.emplace_back("pad_offset", G(v.pad_offset));
  if (!std::isnan(v.rolling_resistance)) e.emplace_back("rolling_resistance", G(v.rolling_resistance));
  if (!std::isnan(v.slope)) e.emplace_back("slope", G(v.slope));
  if (!std::isnan(v.binding_strength)) e.emplace_back("binding_strength", G(v.binding_strength));
  e.emplace_back("gyro_bias", List(v.gyro_bias));
  e.emplace_back("motor_encoder_offset", List(v.motor_encoder_offset));
  e.emplace_back("joint_encoder_offset", List(v.joint_encoder_offset));
  e.emplace_back("transport_delay", G(v.transport_delay_s));
  return e;
}

ModelVariation FromFile(const YamlFile& f, uint64_t* seed) {
  const YAML::Node& root = f.root();
  if (!root.IsMap()) throw ConfigError(f.source(), "", "must be a map of keys to values");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (Keys().count(key) == 0) f.Fail(key, "unknown key");
  }
  ModelVariation v;
  if (seed != nullptr) *seed = f.Has("seed") ? static_cast<uint64_t>(f.Number("seed", 0, 9.0e15)) : 0;
  if (f.Has("body_mass_scale")) {
    const YAML::Node map = f.Section("body_mass_scale");
    for (const auto& kv : map) {
      const std::string name = kv.first.as<std::string>();
      v.body_mass_scale.emplace_back(name, f.Number("body_mass_scale." + name, 0.5, 2.0));
    }
  }
  ReadList(f, "pelvis_com_offset", &v.pelvis_com_offset);
  ReadList(f, "motor_torque_scale", &v.motor_torque_scale);
  if (f.Has("joint_damping_scale")) v.joint_damping_scale = f.Number("joint_damping_scale", 0.1, 10.0);
  if (f.Has("joint_friction_scale")) v.joint_friction_scale = f.Number("joint_friction_scale", 0.1, 10.0);
  if (f.Has("spring_stiffness_scale")) v.spring_stiffness_scale = f.Number("spring_stiffness_scale", 0.5, 2.0);
  if (f.Has("pad_friction")) v.pad_friction = f.Number("pad_friction", 0.01, 3.0);
  if (f.Has("board_mass")) v.board_mass = f.Number("board_mass", 0.1, 50.0);
  if (f.Has("pad_offset")) v.pad_offset = f.Number("pad_offset", -0.02, 0.02);
  if (f.Has("rolling_resistance")) v.rolling_resistance = f.Number("rolling_resistance", 0.0, 0.1);
  if (f.Has("slope")) v.slope = f.Number("slope", -0.2, 0.2);
  if (f.Has("binding_strength")) v.binding_strength = f.Number("binding_strength", 0.0, 1e4);
  ReadList(f, "gyro_bias", &v.gyro_bias);
  ReadList(f, "motor_encoder_offset", &v.motor_encoder_offset);
  ReadList(f, "joint_encoder_offset", &v.joint_encoder_offset);
  if (f.Has("transport_delay")) v.transport_delay_s = f.Number("transport_delay", 0.0, 0.01);
  // The per-element ranges of the lists (and the scene-free ones) as ApplyModelVariation checks them.
  std::string error;
  for (double o : v.pelvis_com_offset)
    if (std::fabs(o) > 0.05) f.Fail("pelvis_com_offset", "must be within +-0.05 m on each axis");
  for (double s : v.motor_torque_scale)
    if (s < 0.5 || s > 1.5) f.Fail("motor_torque_scale", "must be in [0.5, 1.5]");
  if (!CheckLoopVariation(v, &error)) f.Fail("gyro_bias, encoder offsets or transport_delay", error);
  return v;
}

}  // namespace

ModelVariation LoadModelVariationFile(const std::string& path, uint64_t* seed) {
  return FromFile(YamlFile::Load(path), seed);
}

ModelVariation ParseModelVariation(const std::string& text, const std::string& source, uint64_t* seed) {
  return FromFile(YamlFile::Parse(text, source), seed);
}

std::string ModelVariationYaml(const ModelVariation& v, uint64_t seed) {
  std::ostringstream out;
  if (seed != 0) out << "seed: " << seed << "\n";
  for (const auto& [key, value] : Entries(v, false)) out << key << ": " << value << "\n";
  return out.str();
}

std::string ModelVariationJson(const ModelVariation& v, uint64_t seed) {
  std::ostringstream out;
  out << "{";
  bool first = true;
  if (seed != 0) out << "\"seed\": " << seed, first = false;
  for (const auto& [key, value] : Entries(v, true)) {
    out << (first ? "" : ", ") << "\"" << key << "\": " << value;
    first = false;
  }
  out << "}";
  return out.str();
}

}  // namespace csb
