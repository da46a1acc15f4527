// csb/yaml_file.h: the one config reader. Every refusal names the file, the key and the reason in one wording,
// and a lookup never changes the file it reads.
#include <csb/yaml_file.h>

#include <string>

#include <gtest/gtest.h>

namespace csb {
namespace {

const char kText[] = R"(
balance:
  kr: [1, 2, 3]
  gain: 2.5
  name: left
  enabled: true
qp:
  iterations: 40
)";

// The wording of what `read` throws, or "no error".
template <class Read>
std::string ErrorOf(Read read) {
  try {
    read();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlFile, ReadsNestedKeysOfEveryType) {
  const YamlFile f = YamlFile::Parse(kText, "test.yaml");
  EXPECT_EQ(f.Numbers<3>("balance.kr", 0), (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(f.Number("balance.gain", 0, 10), 2.5);
  EXPECT_EQ(f.String("balance.name"), "left");
  EXPECT_TRUE(f.Bool("balance.enabled"));
  EXPECT_EQ(f.Integer("qp.iterations", 1, 100), 40);
  EXPECT_TRUE(f.Has("qp.iterations"));
  EXPECT_FALSE(f.Has("qp.tolerance"));
  EXPECT_FALSE(f.Has("balance.gain.sub"));  // a scalar has no keys below it
}

TEST(YamlFile, EveryRefusalSaysFileKeyAndReason) {
  const YamlFile f = YamlFile::Parse(kText, "test.yaml");
  EXPECT_EQ(ErrorOf([&] { f.Number("balance.kp"); }), "test.yaml: balance.kp: missing");
  EXPECT_EQ(ErrorOf([&] { f.Number("balance.name"); }), "test.yaml: balance.name: not a number");
  EXPECT_EQ(ErrorOf([&] { f.Number("balance.gain", 3, 10); }), "test.yaml: balance.gain: must be in [3, 10]");
  EXPECT_EQ(ErrorOf([&] { f.AtLeast("balance.gain", 2.75); }), "test.yaml: balance.gain: must be >= 2.75");
  EXPECT_EQ(ErrorOf([&] { f.Integer("balance.gain", 0, 10); }),
            "test.yaml: balance.gain: must be a whole number in [0, 10]");
  EXPECT_EQ(ErrorOf([&] { f.Numbers<2>("balance.kr"); }), "test.yaml: balance.kr: must be a list of 2 numbers");
  EXPECT_EQ(ErrorOf([&] { f.Numbers<3>("balance.kr", 2); }),
            "test.yaml: balance.kr: must be a list of 3 numbers >= 2");
  EXPECT_EQ(ErrorOf([&] { f.Bool("balance.name"); }), "test.yaml: balance.name: must be true or false");
  EXPECT_EQ(ErrorOf([&] { f.Section("qp.iterations"); }),
            "test.yaml: qp.iterations: must be a map of keys to values");
}

TEST(YamlFile, NonFiniteAndHugeNumbersAreRefused) {
  const YamlFile f = YamlFile::Parse("a: .nan\nb: .inf\nc: 1e300\n", "t.yaml");
  EXPECT_EQ(ErrorOf([&] { f.Number("a"); }), "t.yaml: a: not finite");
  EXPECT_EQ(ErrorOf([&] { f.Positive("b"); }), "t.yaml: b: not finite");
  EXPECT_EQ(ErrorOf([&] { f.Integer("c", 0, 100); }), "t.yaml: c: must be a whole number in [0, 100]");
}

TEST(YamlFile, ALookupOfAMissingKeyLeavesTheTreeAsItWas) {
  const YamlFile f = YamlFile::Parse(kText, "test.yaml");
  const std::string before = YAML::Dump(f.root());
  EXPECT_FALSE(f.Has("balance.kd"));
  ErrorOf([&] { f.Number("nothing.here"); });
  EXPECT_EQ(YAML::Dump(f.root()), before);
}

TEST(YamlFile, UnreadableOrBrokenFilesAreRefusedAsAWhole) {
  const ConfigError missing = [] {
    try {
      YamlFile::Load("/nonexistent/config.yaml");
    } catch (const ConfigError& e) {
      return e;
    }
    return ConfigError("", "", "no error");
  }();
  EXPECT_STREQ(missing.what(), "/nonexistent/config.yaml: cannot read the file");
  EXPECT_EQ(missing.file(), "/nonexistent/config.yaml");
  EXPECT_EQ(missing.key(), "");
  EXPECT_NE(ErrorOf([] { YamlFile::Parse("a: [1, 2\n", "broken.yaml"); }).find("broken.yaml: not valid YAML"),
            std::string::npos);
}

}  // namespace
}  // namespace csb
