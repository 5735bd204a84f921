// The isolator's parameter file: the bundled default loads and means what it says;
// every kind of bad file is rejected with the file, line and key.
#include <fstream>
#include <regex>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/isolation/params_yaml.h"
#include "faultline/isolation/strict_yaml.h"
#include "test_paths.h"

namespace faultline::isolation {
namespace {

using ::testing::HasSubstr;
using faultline::testing::SourcePath;

// The hand-written, annotated parameter file (the calibrated default is written by a
// program: its layout is WriteParams', tested in params_writer_test.cc).
std::string ReadDefault() {
  std::ifstream in(SourcePath("scenarios/params/handset.yaml"));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ParamsYaml, BundledCalibratedDefaultLoadsWithTheHandsetRelationsAndTiedNoEvidence) {
  const IsolatorParams calibrated = LoadParamsFile(SourcePath("scenarios/params/default.yaml"));
  const IsolatorParams handset = LoadParamsFile(SourcePath("scenarios/params/handset.yaml"));
  EXPECT_EQ(calibrated.relations.size(), handset.relations.size());
  for (const auto& [action, related] : handset.relations) {
    ASSERT_EQ(calibrated.relations.count(action), 1u) << action;
    EXPECT_EQ(calibrated.relations.at(action).size(), related.size()) << action;
  }
  for (FailureType t : kAllFailureTypes) {
    const FailureModelParams& m = calibrated.models[static_cast<std::size_t>(t)];
    EXPECT_DOUBLE_EQ(m.cpt_success[0], m.cpt_failure[0]) << FailureTypeKey(t);
  }
}

TEST(ParamsYaml, BundledHandsetLoadsWithTheRelationTable) {
  const IsolatorParams p = LoadParamsFile(SourcePath("scenarios/params/handset.yaml"));
  EXPECT_EQ(p.mode, VerticalMode::kExact);
  EXPECT_DOUBLE_EQ(p.threshold, 0.5);
  ASSERT_EQ(p.relations.count("pick-up"), 1u);
  const std::vector<Relation>& pick = p.relations.at("pick-up");
  ASSERT_EQ(pick.size(), 4u);
  EXPECT_EQ(pick[0].type, FailureType::kExternal);
  EXPECT_EQ(pick[2].type, FailureType::kVision);
  EXPECT_EQ(pick[2].argument, 0);
  const std::vector<Relation>& stack = p.relations.at("stack");
  EXPECT_EQ(stack[2].type, FailureType::kVision);
  EXPECT_EQ(stack[2].argument, 1);  // vision(arg2): the base block
  const FailureModelParams& v = p.models[static_cast<std::size_t>(FailureType::kVision)];
  EXPECT_DOUBLE_EQ(v.cpt_failure[kVisionUnrecognised], 0.59);
  // No-evidence symbols are uninformative by construction of the defaults.
  for (FailureType t : kAllFailureTypes) {
    const FailureModelParams& m = p.models[static_cast<std::size_t>(t)];
    EXPECT_DOUBLE_EQ(m.cpt_success[0], m.cpt_failure[0]) << FailureTypeKey(t);
  }
}

struct BadCase {
  const char* name;
  const char* find;     // a line of the default file to replace (regex)
  const char* replace;  // its replacement
  const char* message;  // expected in the error, after "bad.yaml:LINE:COL: "
  int line_offset = 0;  // where the parser reports relative to the edited line
};

class ParamsYamlRejects : public ::testing::TestWithParam<BadCase> {};

// Each case edits one line of the bundled default, so the error's line number is
// that of the edited line: the test checks "bad.yaml:<line>:" exactly.
TEST_P(ParamsYamlRejects, NamesFileLineAndKey) {
  const std::string original = ReadDefault();
  const std::regex pattern(GetParam().find);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(original, match, pattern)) << GetParam().find;
  const std::string text = original.substr(0, static_cast<std::size_t>(match.position(0))) +
                           GetParam().replace +
                           original.substr(static_cast<std::size_t>(match.position(0) + match.length(0)));
  const auto line = 1 + GetParam().line_offset + std::count(original.begin(), original.begin() + match.position(0), '\n');
  try {
    ParseParams(text, "bad.yaml");
    FAIL() << "accepted: " << GetParam().name;
  } catch (const faultline::yaml::YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.yaml:" + std::to_string(line) + ":")) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ParamsYamlRejects,
    ::testing::Values(
        BadCase{"CptSum", "failure: \\{unobserved: 0.30, detected: 0.05,",
                "failure: {unobserved: 0.40, detected: 0.05,",
                "models.vision.cpt.failure: probabilities sum to 1.1, not 1"},
        BadCase{"Negative", "prior: 0.05           # P\\(failure\\)", "prior: -0.05 #",
                "models.vision.prior: value -0.05 is outside [0, 1]"},
        BadCase{"AboveOne", "recovery: 0.01", "recovery: 1.5",
                "models.gripper.recovery: value 1.5 is outside [0, 1]"},
        BadCase{"NotANumber", "threshold: 0.5 ", "threshold: high ",
                "threshold: expected a number, got 'high'"},
        BadCase{"UnknownModelType", "  external:               #", "  weather:                #",
                "models.weather: unknown failure model type 'weather'"},
        BadCase{"UnknownTopKey", "carry_belief: true", "carry_belif: true",
                "carry_belif: unknown key 'carry_belif'"},
        BadCase{"UnknownModelKey", "tick_onset: 0.2       # B", "tick_onest: 0.2 # B",
                "models.vision: missing required key 'tick_onset' (found 'tick_onest' at line",
                -3},  // the map of models.vision starts 3 lines above
        BadCase{"UnknownSymbol", "success: \\{idle: 0.50,", "success: {idel: 0.50,",
                "models.gripper.cpt.success.idel: unknown gripper symbol 'idel'"},
        BadCase{"BadMode", "mode: exact ", "mode: fast ", "mode: unknown mode 'fast'"},
        BadCase{"RelationSyntax", "put-down:    \\[gripper", "put-down:    [gripper(arg1)",
                "relations.put-down[0]: 'gripper(arg1)' takes no argument"},
        BadCase{"RelationNeedsArg", "move-to-obj: \\[vision\\(arg1\\)", "move-to-obj: [vision",
                "relations.move-to-obj[0]: 'vision' needs an object argument"},
        BadCase{"RelationUnknown", "move-to-loc: \\[localization, gripper\\]",
                "move-to-loc: [localization, teleport]",
                "relations.move-to-loc[1]: unknown failure model type 'teleport'"},
        BadCase{"ZeroTickOnset", "tick_onset: 0.2       # B", "tick_onset: 0.0 # B",
                "models.vision.tick_onset: must be > 0"},
        BadCase{"EvidenceWeightAboveOne", "    tick_onset: 0.2       # B",
                "    tick_onset: 0.2\n    evidence_weight: 1.5 # B",
                "models.vision.evidence_weight: value 1.5 is outside [0, 1]", 1},
        BadCase{"ZeroEvidenceWeight", "    tick_onset: 0.2       # B",
                "    tick_onset: 0.2\n    evidence_weight: 0 # B",
                "models.vision.evidence_weight: must be > 0", 1},
        BadCase{"Version", "version: 2", "version: 7", "version: unsupported version 7"},
        BadCase{"VersionOne", "version: 2", "version: 1",
                "version: version 1 predates the gripper symbol closed_empty (version 2)"},
        BadCase{"UnknownEmissions", "mode: exact ", "emissions: markov\nmode: exact ",
                "emissions: unknown emission model 'markov'"},
        BadCase{"AutoregressiveWithoutTables", "mode: exact ", "emissions: autoregressive\nmode: exact ",
                "models.vision: missing required key 'next'", 36},  // models.vision's first key
        BadCase{"RunBinsWithIndependentEmissions", "mode: exact ", "run_bins: [1, 4]\nmode: exact ",
                "run_bins: run-length classes need `emissions: autoregressive`"},
        BadCase{"RunBinsFromTwo", "mode: exact ", "emissions: autoregressive\nrun_bins: [2, 4]\nmode: exact ",
                "run_bins[0]: the first class must start at 1 tick", 1},
        BadCase{"RunBinsNotIncreasing", "mode: exact ", "emissions: autoregressive\nrun_bins: [1, 4, 4]\nmode: exact ",
                "run_bins[2]: must be above the class before it", 1},
        BadCase{"RunBinsTooLong", "mode: exact ", "emissions: autoregressive\nrun_bins: [1, 65]\nmode: exact ",
                "run_bins[1]: must be from 1 to 64 ticks", 1},
        BadCase{"TablesWithIndependentEmissions", "    tick_onset: 0.2       # B",
                "    tick_onset: 0.2\n    next: {} # B", "models.vision.next: next-symbol tables need", 1},
        BadCase{"ByActionUnrelated", "    tick_onset: 0.2       # B",
                "    tick_onset: 0.2\n    by_action: {move-to-loc: {evidence_weight: 0.5}} # B",
                "models.vision.by_action.move-to-loc: the relation table does not relate vision to 'move-to-loc'", 1},
        BadCase{"ByActionCptSum", "    tick_onset: 0.2       # B",
                "    tick_onset: 0.2\n    by_action: {pick-up: {evidence_weight: 0.5, cpt: {success: {unobserved: 0.5, "
                "detected: 0.5, displaced: 0, unrecognised: 0, missing: 0}, failure: {unobserved: 0.5, detected: 0.6, "
                "displaced: 0, unrecognised: 0, missing: 0}}}} # B",
                "models.vision.by_action.pick-up.cpt.failure: probabilities sum to 1.1, not 1", 1},
        BadCase{"ByActionDetectionUnknownCheck", "    tick_onset: 0.2       # B",
                "    tick_onset: 0.2\n    by_action: {pick-up: {evidence_weight: 0.5, cpt: {success: {unobserved: 0.5, "
                "detected: 0.5, displaced: 0, unrecognised: 0, missing: 0}, failure: {unobserved: 0.5, detected: 0.5, "
                "displaced: 0, unrecognised: 0, missing: 0}}, detection: {success: {teleport: 1}}}} # B",
                "models.vision.by_action.pick-up.detection.success.teleport: 'teleport' is not one of the detection_checks",
                1},
        BadCase{"ZeroDropRadius", "drop_radius_m: 0.25 ", "drop_radius_m: 0 ",
                "features.drop_radius_m: value 0 is outside"},
        BadCase{"Syntax", "threshold: 0.5 ", "threshold: [0.5 ", "YAML syntax error", 1}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ParamsYaml, EvidenceWeightIsOptionalAndDefaultsToOne) {
  std::string text = ReadDefault();
  for (FailureType t : kAllFailureTypes) {
    EXPECT_EQ(ParseParams(text, "handset.yaml").models[static_cast<std::size_t>(t)].evidence_weight, 1.0)
        << FailureTypeKey(t);
  }
  const std::string line = "    tick_onset: 0.2       # B";
  text.replace(text.find(line), line.size(), "    tick_onset: 0.2\n    evidence_weight: 0.05 # B");
  const IsolatorParams p = ParseParams(text, "handset.yaml");
  EXPECT_EQ(p.models[static_cast<std::size_t>(FailureType::kVision)].evidence_weight, 0.05);
  EXPECT_EQ(p.models[static_cast<std::size_t>(FailureType::kGripper)].evidence_weight, 1.0);
}

TEST(ParamsYaml, MissingFileNamesThePath) {
  try {
    LoadParamsFile("/no/such/params.yaml");
    FAIL();
  } catch (const faultline::yaml::YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/no/such/params.yaml: cannot open file"));
  }
}

TEST(ParamsYaml, MissingModelIsNamed) {
  std::string text = ReadDefault();
  text = text.substr(0, text.find("  external:"));
  try {
    ParseParams(text, "bad.yaml");
    FAIL();
  } catch (const faultline::yaml::YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing required key 'external'"));
  }
}

}  // namespace
}  // namespace faultline::isolation
