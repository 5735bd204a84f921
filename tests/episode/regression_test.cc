// Seeded regression scenarios: every bundled fault scenario (and the fault-free ones)
// runs through the whole loop; the record's essentials (faults and whether they
// manifested, detection, top candidates) must equal a golden file, and the isolator
// must name the injected cause. Regenerate the goldens with FAULTLINE_UPDATE_GOLDEN=1,
// and say why in the commit message.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "episode_loop.h"
#include "faultline/isolation/params_yaml.h"
#include "run_command.h"
#include "scenario_loader.h"
#include "test_paths.h"

namespace faultline::tools {
namespace {

using faultline::testing::SourcePath;

struct Case {
  std::string scenario;  ///< under scenarios/
  /// Types the exact-mode isolator must name above its threshold, among possibly others
  /// (empty: no detection).
  std::set<std::string> causes;
  /// For a cause that lies in an earlier action: the plan index the isolator must put it at.
  int cause_action = -1;
  /// A known miss: this one of `causes` must NOT be isolated (the golden pins what is
  /// named instead), so that a fix shows up here too; `why` says what hides it.
  std::string missed = "";
  std::string why = "";
};

std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.scenario; }

// The record's essentials, the part a behaviour change would move.
nlohmann::json Essentials(const nlohmann::json& r) {
  nlohmann::json e;
  e["status"] = r["status"];
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : r["faults"]) {
    faults.push_back({{"type", f["type"]}, {"target", f["target"]}, {"mode", f["mode"]},
                      {"started", f["started"]}, {"manifested", f["manifested"]}});
  }
  e["faults"] = faults;
  nlohmann::json verdicts = nlohmann::json::array();
  for (const auto& a : r["actions"]) verdicts.push_back(a["action"].get<std::string>() + ": " +
                                                        a["status"].get<std::string>() + " / truth " +
                                                        a["truth"].get<std::string>());
  e["actions"] = verdicts;
  if (r["detection"].is_null()) {
    e["detection"] = nullptr;
  } else {
    e["detection"] = {{"action_index", r["detection"]["action_index"]}, {"action", r["detection"]["action"]}};
    const double threshold = r["isolation"]["threshold"].get<double>();
    for (const char* mode : {"exact", "paper", "flat"}) {
      nlohmann::json named = nlohmann::json::array();
      for (const auto& c : r["isolation"][mode]) {
        if (c["probability"].get<double>() >= threshold) {
          named.push_back(c["model"].get<std::string>() + " from action " + c["onset_action"].dump());
        }
      }
      e["isolated"][mode] = named;
      e["top"][mode] = r["isolation"][mode][0]["model"];
    }
  }
  return e;
}

class Regression : public ::testing::TestWithParam<Case> {};

TEST_P(Regression, RecordMatchesGoldenAndNamesTheInjectedCause) {
  const Case& c = GetParam();
  const sim::Scenario scenario = LoadScenario(SourcePath("scenarios/" + c.scenario + ".yaml"));
  EpisodeRunner runner(isolation::LoadParamsFile(DefaultParamsPath()));
  const nlohmann::json record = runner.Run(scenario, scenario.seed, 0);
  const nlohmann::json got = Essentials(record);

  std::string stem = c.scenario;
  std::replace(stem.begin(), stem.end(), '/', '_');
  const std::string golden_path = SourcePath("tests/data/regression/" + stem + ".golden.json");
  if (std::getenv("FAULTLINE_UPDATE_GOLDEN") != nullptr) {
    std::filesystem::create_directories(std::filesystem::path(golden_path).parent_path());
    std::ofstream(golden_path) << got.dump(2) << "\n";
  }
  std::ifstream in(golden_path);
  ASSERT_TRUE(in) << golden_path << " missing; run with FAULTLINE_UPDATE_GOLDEN=1";
  const nlohmann::json golden = nlohmann::json::parse(in);
  EXPECT_EQ(got, golden) << "got:\n" << got.dump(2) << "\nfull record:\n" << record.dump(2);

  // Independently of the golden: the right cause, and every injected fault manifested.
  for (const auto& f : record["faults"]) EXPECT_TRUE(f["manifested"].get<bool>()) << f.dump();
  if (c.causes.empty()) {
    EXPECT_TRUE(record["detection"].is_null()) << "false alarm: " << record["detection"].dump();
    return;
  }
  ASSERT_FALSE(record["detection"].is_null()) << "the fault went undetected";
  std::set<std::string> named;
  const double threshold = record["isolation"]["threshold"].get<double>();
  for (const auto& m : record["isolation"]["exact"]) {
    if (m["probability"].get<double>() >= threshold) named.insert(m["type"].get<std::string>());
  }
  // Every injected cause is named, except a known miss. Extra candidates are pinned by the
  // golden, not forbidden here: the model whose symptoms look alike can be named too
  // (localization beside external with one object in view; README, known limitations).
  for (const std::string& cause : c.causes) {
    if (cause == c.missed) {
      EXPECT_EQ(named.count(cause), 0u) << cause << " is isolated now, though listed as a known miss ("
                                        << c.why << "): update the case";
      continue;
    }
    EXPECT_TRUE(named.count(cause) == 1) << cause << " not isolated: " << record["isolation"]["exact"].dump(2);
  }
  if (c.cause_action >= 0) {
    ASSERT_EQ(c.causes.size(), 1u);
    for (const auto& m : record["isolation"]["exact"]) {
      if (m["type"] == *c.causes.begin()) {
        EXPECT_EQ(m["onset_action"], c.cause_action) << "the cause lies in an earlier action: " << m.dump();
      }
    }
  }
}

// Why the tempered exact mode (evidence_weight from calibration) misses these causes.
constexpr const char* kLostFromView =
    "the robot drives to the wrong place, the objects leave the view: ExternalEvent reads 'gone' for "
    "the rest of the action while Localization has no reference, so external outweighs localization";
constexpr const char* kOneReference =
    "one displaced object is all that shows: Localization reads it as a common shift, and with "
    "tempered evidence neither model clears the threshold alone";

INSTANTIATE_TEST_SUITE_P(
    Bundled, Regression,
    ::testing::Values(Case{"transport", {}}, Case{"blocks_tower", {}}, Case{"table", {}},
                      Case{"faults/vision_degrade_transport", {"vision"}},
                      Case{"faults/vision_misidentify_tower", {"vision"}},
                      Case{"faults/gripper_weak_transport", {"gripper"}},
                      Case{"faults/gripper_no_close_table", {"gripper"}},
                      Case{"faults/localization_jump_tower", {"localization"}, -1, "localization", kLostFromView},
                      Case{"faults/localization_bias_table", {"localization"}},
                      Case{"faults/localization_jump_transport", {"localization"}, -1, "localization", kLostFromView},
                      Case{"faults/external_move_transport", {"external"}, -1, "external", kOneReference},
                      Case{"faults/external_knock_tower", {"external"}, 0},
                      Case{"faults/external_remove_table", {"external"}},
                      Case{"faults/two_faults_tower", {"vision", "external"}, -1, "external", kOneReference}),
    [](const ::testing::TestParamInfo<Case>& param) {
      std::string name = param.param.scenario;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace faultline::tools
