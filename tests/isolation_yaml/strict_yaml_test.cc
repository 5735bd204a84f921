// The strict YAML layer every loader shares: bounds before parsing, and
// file:line:col: key messages.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/isolation/strict_yaml.h"

namespace faultline::yaml {
namespace {

using ::testing::HasSubstr;

TEST(StrictYaml, DeepFlowNestingIsRejectedBeforeParsing) {
  // 100000 nested lists would overflow yaml-cpp's recursive parser's stack.
  const std::string text = "a: " + std::string(100000, '[') + std::string(100000, ']');
  try {
    LoadString(text, "deep.yaml");
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("deep.yaml:1: nesting deeper than the limit of 64"));
  }
}

TEST(StrictYaml, DeepBlockNestingIsRejectedBeforeParsing) {
  std::string text;
  for (int i = 0; i < 400; ++i) text += std::string(static_cast<std::size_t>(2 * i), ' ') + "k:\n";
  EXPECT_THROW(LoadString(text, "deep.yaml"), YamlError);
}

TEST(StrictYaml, OversizedInputIsRejected) {
  LoadLimits limits;
  limits.max_bytes = 10;
  EXPECT_THAT([&] { LoadString("a: 12345678901", "big.yaml", limits); },
              ::testing::ThrowsMessage<YamlError>(HasSubstr("big.yaml: file is 14 bytes")));
}

TEST(StrictYaml, BracketsInsideQuotesAndCommentsDoNotCount) {
  const std::string text = "a: '" + std::string(200, '[') + "'\nb: 1 # " + std::string(200, '{') + "\n";
  const YAML::Node root = LoadString(text, "ok.yaml");
  EXPECT_EQ(root["b"].as<int>(), 1);
}

TEST(StrictYaml, ReaderNamesLineColumnAndDottedKey) {
  const YAML::Node root = LoadString("outer:\n  inner:\n    x: [1, two, 3]\n", "f.yaml");
  MapReader r(root, "f.yaml");
  MapReader inner = r.Map("outer").Map("inner");
  EXPECT_THAT([&] { inner.Doubles("x"); },
              ::testing::ThrowsMessage<YamlError>(HasSubstr("f.yaml:3:12: outer.inner.x[1]: expected a number, got 'two'")));
}

TEST(StrictYaml, FinishRejectsUnreadKeysAndListsTheKnownOnes) {
  const YAML::Node root = LoadString("alpha: 1\nbeta: 2\n", "f.yaml");
  MapReader r(root, "f.yaml");
  EXPECT_EQ(r.Int("alpha"), 1);
  EXPECT_THAT([&] { r.Finish(); },
              ::testing::ThrowsMessage<YamlError>(HasSubstr("f.yaml:2:1: beta: unknown key 'beta' (expected one of: alpha)")));
}

TEST(StrictYaml, NonFiniteNumbersAreRejected) {
  const YAML::Node root = LoadString("x: .nan\n", "f.yaml");
  MapReader r(root, "f.yaml");
  EXPECT_THROW(r.Double("x"), YamlError);
}

TEST(StrictYaml, NumberBeyondDoubleIsAnInputError) {
  const YAML::Node root = LoadString("threshold: 1e400\n", "f.yaml");
  MapReader r(root, "f.yaml");
  EXPECT_THAT([&] { r.Double("threshold"); },
              ::testing::ThrowsMessage<YamlError>(HasSubstr("f.yaml:1:12: threshold: expected a number, got '1e400'")));
}

// yaml-cpp alone keeps the first of two equal keys; the second is refused where it stands.
TEST(StrictYaml, DuplicateKeyNamesBothLines) {
  EXPECT_THAT([] { LoadString("plan: [a]\nname: x\nplan: [b]\n", "f.yaml"); },
              ::testing::ThrowsMessage<YamlError>(HasSubstr("f.yaml:3:1: plan: duplicate key 'plan' (first at line 1)")));
}

TEST(StrictYaml, DuplicateKeyInANestedFlowMappingNamesItsPath) {
  EXPECT_THAT([] { LoadString("models:\n  - {name: a, cpt: {x: 1, x: 2}}\n", "f.yaml"); },
              ::testing::ThrowsMessage<YamlError>(HasSubstr("f.yaml:2:27: models[0].cpt.x: duplicate key 'x'")));
}

TEST(StrictYaml, EqualKeysInSiblingMappingsAreFine) {
  const YAML::Node root = LoadString("a: {x: 1}\nb: {x: 2}\nc: [{x: 3}, {x: 4}]\n", "f.yaml");
  EXPECT_EQ(root["c"][1]["x"].as<int>(), 4);
}

TEST(StrictYaml, KeyThatIsNotAScalarIsAnInputError) {
  for (const char* text : {"? [a, b]\n: 1\n", "? {a: 1}\n: 1\n", "base: &k x\n*k : 1\n", ": 1\n"}) {
    EXPECT_THAT([&] { LoadString(text, "f.yaml"); },
                ::testing::ThrowsMessage<YamlError>(HasSubstr("a mapping key must be a name (a scalar)")))
        << text;
  }
}

TEST(StrictYaml, AliasesOfValuesStillLoad) {
  const YAML::Node root = LoadString("a: &v [1, 2]\nb: *v\n", "f.yaml");
  EXPECT_EQ(root["b"][1].as<int>(), 2);
}

TEST(StrictYaml, DirectoryIsNamedAsADirectory) {
  EXPECT_THAT([] { LoadFile("/"); }, ::testing::ThrowsMessage<YamlError>(HasSubstr("/: is a directory, not a file")));
}

}  // namespace
}  // namespace faultline::yaml
