// Campaign files and episode derivation (faultline/campaign/campaign_spec.h): the
// random stream against SplitMix64's reference values and an independent
// re-implementation, purity of DeriveEpisode in (master_seed, k), a golden list of
// the smoke campaign's episodes, and the error contract of campaign files.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "faultline/campaign/campaign_spec.h"
#include "faultline/isolation/strict_yaml.h"
#include "golden.h"
#include "test_paths.h"

namespace faultline::campaign {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using faultline::testing::SourcePath;

TEST(EpisodeRng, SplitMix64MatchesTheReferenceSequence) {
  // Outputs of Vigna's splitmix64.c from state 1234567 (also recomputed in Python).
  std::uint64_t state = 1234567;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                    4593380528125082431ULL, 16408922859458223821ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(SplitMix64Next(&state), e);
}

TEST(EpisodeRng, StreamOfEpisodeKIsTheDocumentedOne) {
  // Recomputed independently (Python, the formula of campaign_spec.h):
  //   state = Mix64(7) ^ Mix64(k + 0x9E3779B97F4A7C15); seed = first output;
  //   second output >> 11 * 2^-53 = u.
  struct Row {
    std::uint64_t k, seed;
    double u;
  };
  for (const Row& r : {Row{0, 3370826928119983353ULL, 0.6688415392610098},
                       Row{1, 2433416949168912631ULL, 0.48907999413702874},
                       Row{23, 2931253094159716602ULL, 0.9911523446708177}}) {
    EpisodeRng rng(7, r.k);
    EXPECT_EQ(rng.Next(), r.seed) << "k = " << r.k;
    // Exact: both sides are the same 53-bit integer times 2^-53.
    EXPECT_EQ(rng.Uniform01(), r.u) << "k = " << r.k;
  }
}

TEST(EpisodeRng, IndexIsTheHighWordOfTheProduct) {
  // floor(x * n / 2^64) for x = 2^63 (n/2) and x = 2^64 - 1 (n - 1), checked with a
  // fixed state: find the x of the next output first.
  EpisodeRng a(1, 2), b(1, 2);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.Next();
    const int n = 1 + i * 7919 % 100000;
    const long double expected = std::floor(static_cast<long double>(x) * n / 18446744073709551616.0L);
    EXPECT_EQ(b.Index(n), static_cast<int>(expected));
  }
}

class SmokeCampaign : public ::testing::Test {
 protected:
  static const Campaign& Get() {
    static const Campaign c = LoadCampaign(SourcePath("scenarios/campaigns/smoke.yaml"));
    return c;
  }
};

TEST_F(SmokeCampaign, EpisodeSpecIsAPureFunctionOfSeedAndIndex) {
  const Campaign& c = Get();
  // Forward, backward and a fresh load of the file give the same specifications.
  std::vector<nlohmann::json> forward, backward(static_cast<std::size_t>(c.episodes));
  for (int k = 0; k < c.episodes; ++k) forward.push_back(SpecJson(c, DeriveEpisode(c, k)));
  for (int k = c.episodes - 1; k >= 0; --k) backward[static_cast<std::size_t>(k)] = SpecJson(c, DeriveEpisode(c, k));
  const Campaign again = LoadCampaign(SourcePath("scenarios/campaigns/smoke.yaml"));
  for (int k = 0; k < c.episodes; ++k) {
    EXPECT_EQ(forward[static_cast<std::size_t>(k)], backward[static_cast<std::size_t>(k)]) << k;
    EXPECT_EQ(forward[static_cast<std::size_t>(k)], SpecJson(again, DeriveEpisode(again, k))) << k;
  }
  // Changing the episode count does not change an episode.
  Campaign more = c;
  more.episodes = 1000;
  EXPECT_EQ(SpecJson(more, DeriveEpisode(more, 5)), forward[5]);
}

TEST_F(SmokeCampaign, EpisodesMatchTheGoldenList) {
  const Campaign& c = Get();
  nlohmann::json specs = nlohmann::json::array();
  for (int k = 0; k < c.episodes; ++k) specs.push_back(SpecJson(c, DeriveEpisode(c, k)));
  const nlohmann::json golden = faultline::testing::GoldenFor(specs, "tests/campaign/data/smoke_specs.json", 1);
  ASSERT_EQ(golden.size(), specs.size());
  for (std::size_t k = 0; k < specs.size(); ++k) EXPECT_EQ(specs[k], golden[k]) << "episode " << k;
  // The first episodes' seeds and scenarios are the independently computed ones above
  // (scenario weights 1:1, so u < 0.5 picks transport).
  EXPECT_EQ(golden[0]["seed"].get<std::uint64_t>(), 3370826928119983353ULL);
  EXPECT_EQ(golden[0]["scenario"], "table");
  EXPECT_EQ(golden[1]["scenario"], "transport");
}

TEST(DefaultCampaign, ClassFrequenciesFollowTheWeightsAndEveryDrawIsValid) {
  const Campaign c = LoadCampaign(SourcePath("scenarios/campaigns/default.yaml"));
  EXPECT_EQ(c.episodes, 240);
  constexpr int kN = 3000;
  std::map<std::string, int> count;
  for (int k = 0; k < kN; ++k) {
    const EpisodeSpec s = DeriveEpisode(c, k);  // validates every drawn fault (sim::ValidateFault)
    const sim::Scenario& sc = c.scenarios[static_cast<std::size_t>(s.scenario)].scenario;
    ++count[s.faults.empty() ? "none" : sim::FaultTypeName(s.faults[0].type)];
    for (const sim::FaultSpec& f : s.faults) {
      if (f.mode == "misidentify") {
        EXPECT_GE(sc.world.objects.size(), 2u);
      }
      ASSERT_LT(f.onset.action, static_cast<int>(sc.plan.size()));
    }
  }
  // Five equal weights: each count ~ Binomial(3000, 0.2), sd = sqrt(3000 * 0.2 * 0.8)
  // = 21.9; 5 sd = 110 makes a false failure practically impossible.
  for (const char* cls : {"none", "vision", "gripper", "localization", "external"}) {
    EXPECT_NEAR(count[cls], kN / 5, 110) << cls;
  }
}

// ---- campaign file errors ---------------------------------------------------------------

std::string BaseCampaign() {
  return "name: t\n"                                              // 1
         "master_seed: 7\n"                                       // 2
         "episodes: 10\n"                                         // 3
         "timeout_s: 60\n"                                        // 4
         "params: " + SourcePath("scenarios/params/default.yaml") + "\n"  // 5
         "scenarios:\n"                                           // 6
         "  - {path: " + SourcePath("scenarios/transport.yaml") + ", weight: 1}\n"  // 7
         "randomisation:\n"                                       // 8
         "  jitter: {position_m: 0.03, yaw_deg: 10}\n"            // 9
         "  faults:\n"                                            // 10
         "    none: {weight: 1}\n"                                // 11
         "    vision: {weight: 1, modes: [degrade], onset: {actions: [pick-up], time_s: [0, 1]},"
         " intensity: [0.5, 1.0], persistent: 0.5, duration_s: [1, 2]}\n"  // 12
         "    localization: {weight: 1, modes: [bias], yaw_deg: [-5, 5]}\n";  // 13
}

TEST(CampaignFile, BaseOfTheErrorTableLoads) {
  const Campaign c = LoadCampaignFromString(BaseCampaign(), "t.yaml", "/");
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.master_seed, 7u);
  ASSERT_EQ(c.classes.size(), 4u);
  EXPECT_EQ(c.classes[0].weight, 1.0);
  EXPECT_EQ(c.classes[1].weight, 0.0);  // gripper absent: never drawn
  EXPECT_EQ(c.classes[0].intensity.at("degrade").hi, 1.0);
}

TEST(CampaignFile, ControlReplacesEveryScenariosAndEntersTheIdentity) {
  const Campaign plain = LoadCampaignFromString(BaseCampaign(), "t.yaml", "/");
  EXPECT_FALSE(plain.control);
  const EpisodeSpec spec = DeriveEpisode(plain, 0);
  EXPECT_EQ(EpisodeScenario(plain, spec).control, testbed::ControlMode::kPerceived);
  const Campaign oracle = LoadCampaignFromString(BaseCampaign() + "control: oracle\n", "t.yaml", "/");
  EXPECT_EQ(EpisodeScenario(oracle, spec).control, testbed::ControlMode::kOracle);
  EXPECT_EQ(ResolvedJson(plain)["scenarios"][0]["control"], "perceived");
  EXPECT_EQ(ResolvedJson(oracle)["scenarios"][0]["control"], "oracle");
  EXPECT_EQ(SpecJson(plain, spec), SpecJson(oracle, spec)) << "the episode draws do not depend on it";
}

struct ErrorRow {
  std::string name;
  std::string from;  // every occurrence replaced in BaseCampaign() (empty: append `to`)
  std::string to;
  std::string where;  // regex: "t.yaml:line:col: key"
  std::string message;
};

void PrintTo(const ErrorRow& row, std::ostream* os) { *os << row.name; }

class CampaignFileError : public ::testing::TestWithParam<ErrorRow> {};

TEST_P(CampaignFileError, NamesFileLineAndKey) {
  const ErrorRow& row = GetParam();
  std::string text = BaseCampaign();
  if (row.from.empty()) {
    text += row.to;
  } else {
    std::size_t at = text.find(row.from);
    ASSERT_NE(at, std::string::npos) << row.from;
    for (; at != std::string::npos; at = text.find(row.from, at + row.to.size())) {
      text.replace(at, row.from.size(), row.to);
    }
  }
  try {
    LoadCampaignFromString(text, "t.yaml", "/");
    FAIL() << "no error for " << row.name;
  } catch (const yaml::YamlError& e) {
    EXPECT_THAT(e.what(), ContainsRegex(row.where)) << row.name;
    EXPECT_THAT(e.what(), HasSubstr(row.message)) << row.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, CampaignFileError,
    ::testing::Values(
        ErrorRow{"UnknownTopLevelKey", "", "colour: red\n", "t\\.yaml:14:1: ", "unknown key 'colour'"},
        ErrorRow{"SecondEpisodes", "", "episodes: 3\n", "t\\.yaml:14:1: episodes", "duplicate key 'episodes' (first at line 3)"},
        ErrorRow{"UnknownControl", "", "control: magic\n", "t\\.yaml:14:[0-9]+: control", "unknown control mode 'magic'"},
        ErrorRow{"ZeroEpisodes", "episodes: 10", "episodes: 0", "t\\.yaml:[0-9]+:[0-9]+: episodes", "[1, 10000000]"},
        ErrorRow{"EpisodesNotANumber", "episodes: 10", "episodes: ten", "t\\.yaml:3:11: episodes", "integer"},
        ErrorRow{"NegativeMasterSeed", "master_seed: 7", "master_seed: -1", "t\\.yaml:2:14: master_seed",
                 "unsigned 64-bit"},
        ErrorRow{"MissingName", "name: t\n", "", "t\\.yaml:", "missing required key 'name'"},
        ErrorRow{"ZeroTimeout", "timeout_s: 60", "timeout_s: 0", "t\\.yaml:[0-9]+:[0-9]+: timeout_s", "(0, 86400]"},
        ErrorRow{"MissingScenarioFile", "transport.yaml", "no_such.yaml", "no_such\\.yaml", "cannot read"},
        ErrorRow{"NegativeScenarioWeight", "weight: 1}\nrandomisation", "weight: -1}\nrandomisation",
                 "t\\.yaml:7:[0-9]+: scenarios\\[0\\]\\.weight", "outside"},
        ErrorRow{"ScenarioWithItsOwnFaults", "scenarios/transport.yaml", "scenarios/faults/gripper_weak_transport.yaml",
                 "t\\.yaml:7:5: scenarios\\[0\\]", "lists its own faults"},
        ErrorRow{"UnknownMode", "modes: [degrade]", "modes: [teleport]",
                 "t\\.yaml:12:[0-9]+: randomisation\\.faults\\.vision\\.modes", "unknown vision mode 'teleport'"},
        ErrorRow{"EmptyRange", "intensity: [0.5, 1.0]", "intensity: [1.0, 0.5]",
                 "t\\.yaml:12:[0-9]+: randomisation\\.faults\\.vision\\.intensity", "lo > hi"},
        ErrorRow{"VisionIntensityAboveOne", "intensity: [0.5, 1.0]", "intensity: [0.5, 2.0]",
                 "randomisation\\.faults\\.vision\\.intensity", "outside [0, 1]"},
        ErrorRow{"PersistenceNotAProbability", "persistent: 0.5", "persistent: 1.5",
                 "t\\.yaml:12:[0-9]+: randomisation\\.faults\\.vision\\.persistent", ""},
        ErrorRow{"OnsetActionNotInThePlan", "actions: [pick-up]", "actions: [stack]",
                 "t\\.yaml:12:[0-9]+: randomisation\\.faults\\.vision\\.onset\\.actions", "none of these actions"},
        ErrorRow{"UnknownOnsetAction", "actions: [pick-up]", "actions: [fly]",
                 "randomisation\\.faults\\.vision\\.onset\\.actions", "unknown action 'fly'"},
        ErrorRow{"MisidentifyNeedsTwoObjects", "modes: [degrade]", "modes: [misidentify]",
                 "randomisation\\.faults\\.vision", "no mode is possible"},
        ErrorRow{"UnknownKeyInAClass", "persistent: 0.5,", "persistent: 0.5, colour: 1,",
                 "randomisation\\.faults\\.vision", "unknown key 'colour'"},
        ErrorRow{"UnknownFaultClass", "    none: {weight: 1}\n", "    none: {weight: 1}\n    teleport: {weight: 1}\n",
                 "randomisation\\.faults", "unknown key 'teleport'"},
        ErrorRow{"LocalizationKeyOnVision", "persistent: 0.5,", "persistent: 0.5, yaw_deg: [0, 1],",
                 "randomisation\\.faults\\.vision", "unknown key 'yaw_deg'"},
        ErrorRow{"EveryWeightZero", "{weight: 1", "{weight: 0", "randomisation\\.faults", "every fault class weight"},
        ErrorRow{"ClassWithoutWeight", "localization: {weight: 1, ", "localization: {",
                 "randomisation\\.faults\\.localization", "missing required key 'weight'"},
        ErrorRow{"JitterTooLarge", "position_m: 0.03", "position_m: 0.5",
                 "t\\.yaml:9:[0-9]+: randomisation\\.jitter\\.position_m", ""}),
    [](const ::testing::TestParamInfo<ErrorRow>& p) { return p.param.name; });

}  // namespace
}  // namespace faultline::campaign
