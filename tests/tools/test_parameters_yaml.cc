// The "snakeboard:" YAML section that tools/identify writes and processes load (csb/snakeboard/parameters_yaml.h).
#include <gtest/gtest.h>

#include <csb/snakeboard/parameters_yaml.h>

namespace csb::snakeboard {
namespace {

TEST(ParametersYaml, WrittenSectionLoadsBackBitForBit) {
  Parameters fitted;
  fitted.m = 37.25, fitted.l = 0.1352719, fitted.J = 1.0 / 3.0, fitted.Jr = 0.0721, fitted.Jw = 2.5e-3;
  fitted.rolling_resistance = 0.0051234567, fitted.rolling_damping = 1.0 / 700.0;
  Parameters loaded;
  ASSERT_EQ(ParseParametersYaml("# fitted\n" + ParametersYamlSection(fitted) + "fit:\n  iterations: 3\n", &loaded), "");
  EXPECT_EQ(loaded.m, fitted.m);
  EXPECT_EQ(loaded.l, fitted.l);
  EXPECT_EQ(loaded.J, fitted.J);
  EXPECT_EQ(loaded.Jr, fitted.Jr);
  EXPECT_EQ(loaded.Jw, fitted.Jw);
  EXPECT_EQ(loaded.rolling_resistance, fitted.rolling_resistance);
  EXPECT_EQ(loaded.rolling_damping, fitted.rolling_damping);
}

TEST(ParametersYaml, KeysLeftOutKeepTheCallersValues) {
  Parameters p;
  p.J = 0.5;
  ASSERT_EQ(ParseParametersYaml("snakeboard:\n  l: 0.135\n", &p), "");
  EXPECT_EQ(p.l, 0.135);
  EXPECT_EQ(p.J, 0.5);
  EXPECT_EQ(p.m, Parameters{}.m);
}

TEST(ParametersYaml, BadInputIsRefusedAndLeavesTheParameters) {
  const Parameters before;
  Parameters p;
  EXPECT_NE(ParseParametersYaml("ride:\n  kv: 3\n", &p).find("snakeboard: missing"), std::string::npos);
  EXPECT_NE(ParseParametersYaml("snakeboard:\n  mass: 3\n", &p).find("snakeboard.mass: unknown key"),
            std::string::npos);
  EXPECT_NE(ParseParametersYaml("snakeboard:\n  l: wide\n", &p).find("snakeboard.l: not a number"),
            std::string::npos);
  EXPECT_FALSE(ParseParametersYaml("snakeboard:\n  J: -1\n  l: 0.1\n", &p).empty());
  EXPECT_FALSE(ParseParametersYaml("snakeboard: [1, 2\n", &p).empty());
  EXPECT_NE(ParseParametersYaml("snakeboard:\n  rolling_resistance: -0.01\n", &p).find("rolling_resistance must be"),
            std::string::npos);
  EXPECT_NE(ParseParametersYaml("snakeboard:\n  rolling_damping: -1\n", &p).find("rolling_damping must be"),
            std::string::npos);
  EXPECT_EQ(p.l, before.l);
  EXPECT_EQ(p.J, before.J);
  EXPECT_EQ(p.rolling_resistance, before.rolling_resistance);
  EXPECT_NE(LoadParametersYaml("/nonexistent/fit.yaml", &p).find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace csb::snakeboard
