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
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "faultline/testbed/episode_loop.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/common/data_paths.h"
#include "faultline/testbed/scenario_runs.h"
#include "faultline/testbed/scenario_loader.h"
#include "golden.h"
#include "test_paths.h"

namespace faultline::testbed {
namespace {

using faultline::testing::SourcePath;

// What the exact-mode isolator must make of one scenario's episode.
struct Expect {
  /// Types it must name above its threshold, among possibly others (empty: no detection).
  std::set<std::string> causes;
  /// For a cause that lies in an earlier action: the plan index the isolator must put it at.
  int cause_action = -1;
  /// A known miss: this one of `causes` must NOT be isolated (the golden pins what is
  /// named instead), so that a fix shows up here too; `why` says what hides it.
  std::string missed = "";
  std::string why = "";
};

struct Case {
  std::string scenario;  ///< under scenarios/
  Expect expect;         ///< in both control modes
};

using Param = std::tuple<Case, ControlMode>;

// The record's essentials, the part a behaviour change would move.
nlohmann::json Essentials(const record::EpisodeRecord& r) {
  nlohmann::json e;
  e["status"] = r.status;
  nlohmann::json faults = nlohmann::json::array();
  for (const record::FaultTruth& f : r.faults) {
    faults.push_back({{"type", f.type}, {"target", f.target}, {"mode", f.mode}, {"started", f.started},
                      {"manifested", f.manifested}});
  }
  e["faults"] = faults;
  nlohmann::json verdicts = nlohmann::json::array();
  for (const record::ActionOutcome& a : r.actions) verdicts.push_back(a.action + ": " + a.status + " / truth " + a.truth);
  e["actions"] = verdicts;
  if (!r.detection) {
    e["detection"] = nullptr;
    return e;
  }
  e["detection"] = {{"action_index", r.detection->action_index}, {"action", r.detection->action},
                    {"check", r.detection->check}};
  for (const char* mode : {"exact", "paper", "flat"}) {
    const std::vector<record::Candidate>& list = r.isolation->isolators.at(mode);
    nlohmann::json named = nlohmann::json::array();
    for (const record::Candidate& c : list) {
      if (c.probability >= r.isolation->threshold) {
        named.push_back(c.model + " from action " + (c.onset_action ? std::to_string(*c.onset_action) : "null"));
      }
    }
    e["isolated"][mode] = named;
    e["top"][mode] = list.at(0).model;
  }
  return e;
}

class Regression : public ::testing::TestWithParam<Param> {};

// Each control mode has its goldens (the perceived mode's under perceived/).
TEST_P(Regression, RecordMatchesGoldenAndNamesTheInjectedCause) {
  const auto& [c, mode] = GetParam();
  const Expect& expect = c.expect;
  Scenario scenario = LoadScenario(SourcePath("scenarios/" + c.scenario + ".yaml"));
  scenario.control = mode;
  EpisodeRunner runner(isolation::LoadParamsFile(common::DefaultParamsPath()));
  const record::EpisodeRecord record = runner.Run(scenario, scenario.seed, 0);
  std::string stem = c.scenario;
  std::replace(stem.begin(), stem.end(), '/', '_');
  const std::string dir = mode == ControlMode::kOracle ? "tests/data/regression/" : "tests/data/regression/perceived/";
  faultline::testing::ExpectMatchesGolden(Essentials(record), dir + stem + ".golden.json",
                                          "full record:\n" + record::ToJson(record).dump(2));

  // Independently of the golden: the right cause, and every injected fault manifested.
  for (const record::FaultTruth& f : record.faults) EXPECT_TRUE(f.manifested) << f.type << " " << f.target;
  if (expect.causes.empty()) {
    EXPECT_FALSE(record.detection) << "detected (" << record.detection->reason << "), though "
                                   << (expect.why.empty() ? std::string("fault-free") : "a known miss: " + expect.why);
    return;
  }
  ASSERT_TRUE(record.detection) << "the fault went undetected";
  const std::vector<record::Candidate>& exact = record.isolation->isolators.at("exact");
  const std::string exact_text = record::ToJson(record)["isolation"]["exact"].dump(2);
  // What the report predicts (scoring::Predict): the types at or above the threshold, or,
  // when none is, the top candidate's (and any tied with it).
  std::set<std::string> named;
  for (const record::Candidate& m : exact) {
    if (m.probability >= record.isolation->threshold) named.insert(m.type);
  }
  if (named.empty()) {
    double top = 0.0;
    for (const record::Candidate& m : exact) top = std::max(top, m.probability);
    for (const record::Candidate& m : exact) {
      if (m.probability >= top - 1e-9) named.insert(m.type);  // scoring's tie tolerance
    }
  }
  // Every injected cause is named, except a known miss. Extra candidates are pinned by the
  // golden, not forbidden here: the model whose symptoms look alike can be named too
  // (localization beside external with one object in view; README, known limitations).
  for (const std::string& cause : expect.causes) {
    if (cause == expect.missed) {
      EXPECT_EQ(named.count(cause), 0u) << cause << " is isolated now, though listed as a known miss ("
                                        << expect.why << "): update the case";
      continue;
    }
    EXPECT_TRUE(named.count(cause) == 1) << cause << " not isolated: " << exact_text;
  }
  if (expect.cause_action >= 0) {
    ASSERT_EQ(expect.causes.size(), 1u);
    for (const record::Candidate& m : exact) {
      if (m.type == *expect.causes.begin()) {
        EXPECT_EQ(m.onset_action, expect.cause_action) << "the cause lies in an earlier action: " << m.model;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, Regression,
    ::testing::Combine(
        ::testing::Values(
            Case{"transport", {}}, Case{"blocks_tower", {}}, Case{"table", {}},
            Case{"faults/vision_degrade_transport", {{"vision"}}},
            Case{"faults/vision_misidentify_tower", {{"vision"}}},
            Case{"faults/gripper_weak_transport", {{"gripper"}}},
            Case{"faults/gripper_no_close_table", {{"gripper"}}},
            Case{"faults/gripper_no_close_approach_tower", {{"gripper"}}},
            Case{"faults/localization_jump_tower", {{"localization"}}},
            Case{"faults/localization_bias_table", {{"localization"}}},
            Case{"faults/localization_jump_transport", {{"localization"}}},
            Case{"faults/external_move_transport", {{"external"}}},
            Case{"faults/external_knock_tower", {{"external"}}},
            Case{"faults/external_knock_transport", {{"external"}}},
            Case{"faults/external_knock_pickup_table", {{"external"}}},
            Case{"faults/external_remove_table", {{"external"}}},
            Case{"faults/two_faults_tower", {{"vision", "external"}}},
            // The vision fault shows only in the look, which presents the held box; the weak
            // grip (3 N of the grasp's 30 N) reads weak against the commanded force.
            Case{"faults/two_faults_held_transport", {{"vision", "gripper"}}},
            // The box slips out while carried; the look finds it on the floor, painted grey.
            Case{"faults/two_faults_dropped_transport", {{"vision", "gripper"}}}),
        ::testing::Values(ControlMode::kOracle, ControlMode::kPerceived)),
    [](const ::testing::TestParamInfo<Param>& param) {
      std::string name = std::get<0>(param.param).scenario;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name + "_" + ControlModeName(std::get<1>(param.param));
    });

}  // namespace
}  // namespace faultline::testbed
