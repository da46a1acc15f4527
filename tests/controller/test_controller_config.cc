// The controller config loader on broken files: every refusal is a std::runtime_error that names the file and
// the field, never a bare yaml-cpp message, and no value reaches an undefined conversion.
#include "csb/controller/controller_config.h"
#include "temp_path.h"

#include <unistd.h>

#include <cstring>
#include <fstream>
#include <new>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace csb::controller {
namespace {

// The shipped config with one edit, written next to the test's temporary files.
std::string WriteEdited(const std::string& name, const std::function<void(YAML::Node&)>& edit) {
  YAML::Node cfg = YAML::LoadFile(CSB_CONTROLLER_CONFIG);
  cfg["urdf_path"] = std::string(CSB_MODEL_DIR) + "/cassie_reduced.urdf";
  edit(cfg);
  const std::string path = csb::test::TempPath("controller_" + name + ".yaml");
  std::ofstream(path) << cfg << "\n";
  return path;
}

// The message of the error the loader throws, or "" when it accepts the file.
std::string LoadError(const std::string& path) {
  try {
    LoadControllerConfig(path);
  } catch (const YAML::Exception& e) {
    return std::string("unlabelled yaml-cpp error: ") + e.what();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// A config made in place of other data, not loaded (a test's starting point, a node's before its load): every field
// is zero or false, never what the memory held.
TEST(ControllerConfig, ADefaultConfigHoldsNothingOfTheMemoryItWasMadeIn) {
  alignas(ControllerConfig) unsigned char memory[sizeof(ControllerConfig)];
  std::memset(memory, 0xA5, sizeof(memory));
  const ControllerConfig* c = new (memory) ControllerConfig;  // default-initialised, as a member or a local is
  EXPECT_EQ(c->gains.kp_hip_yaw, 0.0);
  EXPECT_EQ(c->gains.joint_damping[0], 0.0);
  EXPECT_EQ(c->weights.wrench[5], 0.0);
  EXPECT_EQ(c->target.com_height, 0.0);
  EXPECT_EQ(c->contact.friction_coefficient, 0.0);
  EXPECT_EQ(c->contact.normal_force_max, 0.0);
  EXPECT_EQ(c->safety.max_tilt_rad, 0.0);
  EXPECT_EQ(c->qp.max_iterations, 0);
  EXPECT_FALSE(c->delay_compensation.enabled);
  EXPECT_EQ(c->delay_compensation.actuation_delay_ms, 0.0);
  EXPECT_EQ(c->ride.frequency, 0.0);
  EXPECT_EQ(c->ride.kv, 0.0);
  EXPECT_FALSE(c->ride.front_pad_left_leg);
  EXPECT_EQ(c->bindings.swing_acceleration_max, 0.0);
  EXPECT_EQ(c->torque_limit[9], 0.0);
  c->~ControllerConfig();
}

TEST(ControllerConfig, ShippedConfigWithAbsoluteModelPathLoads) {
  EXPECT_EQ(LoadError(WriteEdited("shipped", [](YAML::Node&) {})), "");
}

TEST(ControllerConfig, NonNumberInAListNamesFileAndField) {
  const std::string path = WriteEdited("list", [](YAML::Node& c) { c["balance"]["kr"][1] = "stiff"; });
  const std::string error = LoadError(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("balance.kr"), std::string::npos) << error;
}

TEST(ControllerConfig, NestedListInTorqueLimitNamesFileAndField) {
  const std::string path = WriteEdited("nested", [](YAML::Node& c) {
    YAML::Node inner;
    inner.push_back(1.0);
    c["torque_limit"][0] = inner;
  });
  const std::string error = LoadError(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("torque_limit"), std::string::npos) << error;
}

TEST(ControllerConfig, StringFieldGivenAsAMapNamesFileAndField) {
  const std::string path = WriteEdited("string", [](YAML::Node& c) {
    YAML::Node side;
    side["side"] = "left";
    c["ride"]["front_pad_leg"] = side;
  });
  const std::string error = LoadError(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("ride.front_pad_leg"), std::string::npos) << error;
}

TEST(ControllerConfig, HugeIterationCountIsRefusedBeforeTheConversion) {
  const std::string path = WriteEdited("iterations", [](YAML::Node& c) { c["qp"]["max_iterations"] = 1e300; });
  const std::string error = LoadError(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("qp.max_iterations"), std::string::npos) << error;
}

TEST(ControllerConfig, IterationCountAtItsBoundIsAccepted) {
  const std::string path = WriteEdited("iterations_ok", [](YAML::Node& c) { c["qp"]["max_iterations"] = 10000; });
  EXPECT_EQ(LoadError(path), "");
}

// The delay compensation's switch is a boolean, its transport delay measured or configured and its delays in
// range; a tuned delay is taken as written.
TEST(ControllerConfig, DelayCompensationSwitchAndDelaysAreChecked) {
  auto with = [](const std::string& name, const char* key, const YAML::Node& value) {
    return WriteEdited("delay_" + name, [&](YAML::Node& c) { c["delay_compensation"][key] = value; });
  };
  EXPECT_EQ(LoadError(with("on", "enabled", YAML::Node(true))), "");
  EXPECT_TRUE(LoadControllerConfig(with("on2", "enabled", YAML::Node(true))).delay_compensation.enabled);
  EXPECT_FALSE(LoadControllerConfig(with("off", "enabled", YAML::Node(false))).delay_compensation.enabled);
  const std::string maybe = LoadError(with("maybe", "enabled", YAML::Node("maybe")));
  EXPECT_NE(maybe.find("delay_compensation.enabled"), std::string::npos) << maybe;
  const std::string negative = LoadError(with("neg", "transport_delay_ms", YAML::Node(-1.0)));
  EXPECT_NE(negative.find("delay_compensation.transport_delay_ms"), std::string::npos) << negative;
  const std::string huge = LoadError(with("huge", "actuation_delay_ms", YAML::Node(1e300)));
  EXPECT_NE(huge.find("delay_compensation"), std::string::npos) << huge;
  const std::string zero = LoadError(with("zero", "rate_gain_tuned_delay_ms", YAML::Node(0.0)));
  EXPECT_NE(zero.find("delay_compensation.rate_gain_tuned_delay_ms"), std::string::npos) << zero;
  EXPECT_EQ(LoadControllerConfig(with("tuned", "rate_gain_tuned_delay_ms", YAML::Node(2.0)))
                .delay_compensation.rate_gain_tuned_delay_ms,
            2.0);
  // The transport delay is the measured one (shipped) or the configured one; anything else is refused.
  EXPECT_TRUE(LoadControllerConfig(CSB_CONTROLLER_CONFIG).delay_compensation.transport_delay_measured);
  EXPECT_FALSE(LoadControllerConfig(with("configured", "transport_delay", YAML::Node("configured")))
                   .delay_compensation.transport_delay_measured);
  const std::string guessed = LoadError(with("guessed", "transport_delay", YAML::Node("guessed")));
  EXPECT_NE(guessed.find("delay_compensation.transport_delay"), std::string::npos) << guessed;
  EXPECT_NE(guessed.find("measured or configured"), std::string::npos) << guessed;
}

}  // namespace
}  // namespace csb::controller

namespace csb::controller {
namespace {

// --bindings: the bindings section's limits replace the friction contact's, and nothing else changes.
TEST(ControllerConfig, BindingsReplaceTheFrictionContactsLimitsOnly) {
  const ControllerConfig friction = LoadControllerConfig(WriteEdited("bindings", [](YAML::Node&) {}));
  ControllerConfig bound = friction;
  UseBindings(&bound);
  EXPECT_DOUBLE_EQ(bound.contact.friction_coefficient, friction.bindings.friction_coefficient);
  EXPECT_DOUBLE_EQ(bound.ride.swing_acceleration_max, friction.bindings.swing_acceleration_max);
  EXPECT_DOUBLE_EQ(bound.ride.rotor_acceleration_max, friction.bindings.rotor_acceleration_max);
  EXPECT_DOUBLE_EQ(bound.ride.pad_amplitude_max, friction.bindings.pad_amplitude_max);
  EXPECT_DOUBLE_EQ(bound.ride.brake_pad_amplitude_max, friction.bindings.brake_pad_amplitude_max);
  EXPECT_DOUBLE_EQ(bound.ride.frequency, friction.bindings.frequency);
  EXPECT_DOUBLE_EQ(bound.ride.frequency_max, friction.bindings.frequency_max);
  EXPECT_DOUBLE_EQ(bound.ride.brake_frequency_max, friction.bindings.brake_frequency_max);
  // The shipped bindings ask more than the friction contact in each of them.
  EXPECT_GT(bound.contact.friction_coefficient, friction.contact.friction_coefficient);
  EXPECT_GT(bound.ride.swing_acceleration_max, friction.ride.swing_acceleration_max);
  EXPECT_GT(bound.ride.rotor_acceleration_max, friction.ride.rotor_acceleration_max);
  EXPECT_GT(bound.ride.pad_amplitude_max, friction.ride.pad_amplitude_max);
  EXPECT_GT(bound.ride.brake_pad_amplitude_max, friction.ride.brake_pad_amplitude_max);
  EXPECT_GT(bound.ride.frequency_max, friction.ride.frequency_max);
  EXPECT_EQ(bound.contact.normal_force_min, friction.contact.normal_force_min);
  EXPECT_EQ(bound.ride.kv, friction.ride.kv);
  EXPECT_EQ(bound.gains.kp_com, friction.gains.kp_com);
}

TEST(ControllerConfig, BindingsSectionIsRequiredAndChecked) {
  EXPECT_NE(LoadError(WriteEdited("no_bindings", [](YAML::Node& c) { c.remove("bindings"); })).find("bindings"),
            std::string::npos);
  const std::string wide = LoadError(
      WriteEdited("wide_pad", [](YAML::Node& c) { c["bindings"]["pad_amplitude_max"] = 0.5; }));
  EXPECT_NE(wide.find("bindings.pad_amplitude_max"), std::string::npos) << wide;
  const std::string wide_brake = LoadError(
      WriteEdited("wide_brake_pad", [](YAML::Node& c) { c["bindings"]["brake_pad_amplitude_max"] = 0.5; }));
  EXPECT_NE(wide_brake.find("bindings.brake_pad_amplitude_max"), std::string::npos) << wide_brake;
  const std::string missing = LoadError(
      WriteEdited("no_brake_pad", [](YAML::Node& c) { c["ride"].remove("brake_pad_amplitude_max"); }));
  EXPECT_NE(missing.find("ride.brake_pad_amplitude_max"), std::string::npos) << missing;
}

}  // namespace
}  // namespace csb::controller
