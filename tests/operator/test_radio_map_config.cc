#include "radio_map_config.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace csb::operator_radio {
namespace {

std::string ReadShipped() {
  std::ifstream in(CSB_OPERATOR_CONFIG_FILE);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes the shipped file with one text replaced and loads it; the error text when it fails.
std::string LoadWith(const std::string& from, const std::string& to) {
  std::string text = ReadShipped();
  const size_t at = text.find(from);
  if (at == std::string::npos) return "test error: '" + from + "' not in the shipped file";
  text.replace(at, from.size(), to);
  char path[] = "/tmp/operator_config_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return "test error: mkstemp";
  std::FILE* f = fdopen(fd, "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  std::string error;
  try {
    LoadRadioMapConfig(path);
  } catch (const ConfigError& e) {
    error = e.what();
  }
  std::remove(path);
  return error;
}

TEST(RadioMapConfig, TheShippedFileLoadsWithTheDocumentedMap) {
  const RadioMapConfig c = LoadRadioMapConfig(CSB_OPERATOR_CONFIG_FILE);
  const RadioMapConfig defaults;
  EXPECT_EQ(c.channels.mode, defaults.channels.mode);
  EXPECT_EQ(c.channels.speed, defaults.channels.speed);
  EXPECT_EQ(c.channels.heading_rate, defaults.channels.heading_rate);
  EXPECT_EQ(c.channels.lean, defaults.channels.lean);
  EXPECT_EQ(c.channels.speed_limit, defaults.channels.speed_limit);
  EXPECT_EQ(c.rate_hz, 50);
  EXPECT_EQ(c.speed_limit_max, 1.0);
  EXPECT_EQ(c.braking, 1.0);
  EXPECT_TRUE(c.hold_course);
}

TEST(RadioMapConfig, BadValuesAreRefusedNamingTheKey) {
  EXPECT_NE(LoadWith("  mode: 6", "  mode: 8").find("channels.mode: channel 8"), std::string::npos);
  EXPECT_NE(LoadWith("  lean: 7", "  lean: 6").find("two controls on one channel"), std::string::npos);
  EXPECT_NE(LoadWith("  speed: 0 ", "  speed: 16 ").find("channels.speed: must be in [0, 15]"), std::string::npos);
  EXPECT_NE(LoadWith("deadband: 0.05", "deadband: fast").find("deadband: not a number"), std::string::npos);
  EXPECT_NE(LoadWith("  limit_max: 1.0", "  limit_max: 3").find("speed.limit_max"), std::string::npos);
  EXPECT_NE(LoadWith("rate_hz: 50", "").find("rate_hz: missing"), std::string::npos);
  EXPECT_NE(LoadWith("hold_course: true", "hold_course: yes please").find("hold_course: must be true or false"),
            std::string::npos);
}

TEST(RadioMapConfig, AMissingFileIsAClearError) {
  try {
    LoadRadioMapConfig("/nonexistent/operator.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/operator.yaml: cannot read the file"), std::string::npos);
  }
}

}  // namespace
}  // namespace csb::operator_radio
