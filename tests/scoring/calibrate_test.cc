// faultline calibrate's labelling: a model's latent at a tick is failure while a fault of
// its type (and object) is active; nodes and onsets follow from the ticks.
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "faultline/isolation/params_yaml.h"
#include "faultline/scoring/reisolation.h"
#include "test_paths.h"

#include "faultline/common/input_error.h"
#include "faultline/scoring/calibration_records.h"

namespace faultline::scoring {
namespace {

using isolation::FailureType;

// Two actions; a vision fault on red_box starts at 0.25 s, during the first one.
record::EpisodeRecord Record() {
  record::EpisodeRecord r;
  r.status = record::kFailed;
  record::FaultTruth f;
  f.type = "vision";
  f.target = "red_box";
  f.started = true;
  f.start_s = 0.25;
  f.persistent = true;
  f.duration_s = 1.0;
  r.faults = {f};
  r.actions.resize(2);
  r.actions[0].action = "move-to-obj(red_box)";
  r.actions[1].action = "pick-up(red_box)";
  r.features = {{0, {0.1, 0.2, 0.3, 0.4}, {{"Vision(red_box)", "1133"}, {"Vision(blue_box)", "1111"}, {"ExternalEvent", "1111"}}},
                {1, {0.5, 0.6}, {{"Vision(red_box)", "33"}}}};
  return r;
}

TEST(CalibrateCounts, LabelsTicksNodesAndOnsetsFromTheInjectedTruth) {
  isolation::CalibrationCounts counts;
  CountEpisode(Record(), "test", &counts);
  const isolation::TypeCounts& v = counts.counts(FailureType::kVision);
  // red_box: 2 success ticks "detected" (1), then 2 + 2 failure ticks "unrecognised" (3);
  // blue_box: 4 success ticks "detected".
  EXPECT_EQ(v.emissions[0][1], 6.0);
  EXPECT_EQ(v.emissions[1][3], 4.0);
  EXPECT_EQ(v.emissions[1][1], 0.0);
  // First nodes: red_box failed (the fault starts in it), blue_box succeeded; then red F -> F.
  EXPECT_EQ(v.first[0], 1.0);
  EXPECT_EQ(v.first[1], 1.0);
  EXPECT_EQ(v.transitions[1][1], 1.0);
  // The onset within action 0: two ticks without, then the onset tick.
  EXPECT_EQ(v.onset_stay, 2.0);
  EXPECT_EQ(v.onset_start, 1.0);
  // ExternalEvent saw its ticks as success: the vision fault is not its failure.
  EXPECT_EQ(counts.counts(FailureType::kExternal).emissions[0][1], 4.0);
  // The same ticks by action name, for per-action tables.
  ASSERT_EQ(v.by_action.size(), 2u);
  EXPECT_EQ(v.by_action.at("move-to-obj").emissions[0][1], 6.0);
  EXPECT_EQ(v.by_action.at("move-to-obj").emissions[1][3], 2.0);
  EXPECT_EQ(v.by_action.at("pick-up").emissions[1][3], 2.0);
  EXPECT_EQ(v.by_action.at("pick-up").runs, 1.0);
}

TEST(CalibrateCounts, TheDetectionCountsForTheFailedActionByName) {
  record::EpisodeRecord r = Record();
  r.detection = record::Detection{1, "pick-up(red_box)", 0.6, "gone", "seen", ""};
  isolation::CalibrationCounts counts;
  CountEpisode(r, "test", &counts);
  const isolation::TypeCounts& v = counts.counts(FailureType::kVision);
  // Red box's vision failed at the detected action 1: one failure detection by `seen`.
  EXPECT_EQ(v.detection[1].at("seen"), 1.0);
  EXPECT_EQ(v.by_action.at("pick-up").detection[1].at("seen"), 1.0);
  EXPECT_TRUE(v.by_action.at("move-to-obj").detection[1].empty());
}

// A check about an object the failed action does not relate relates its Vision model there
// (isolation::ObserveDetection): the count has that node too, without ticks, its latent
// whether the fault was active at the detection. blue_box's vision fault starts at 0.45 s,
// between move-to-obj (success for it) and the pick-up that `seen` stops at 0.6 s.
TEST(CalibrateCounts, TheObjectTheDetectionNamedHasANodeAtTheFailedAction) {
  record::EpisodeRecord r = Record();
  record::FaultTruth blue = r.faults[0];
  blue.target = "blue_box";
  blue.start_s = 0.45;
  r.faults.push_back(blue);
  r.detection = record::Detection{1, "pick-up(red_box)", 0.6, "object(blue_box) expected in view, not perceived",
                                  "seen", "blue_box"};
  r.features.push_back({2, {0.7}, {{"Vision(blue_box)", "3"}}});  // the look, at blue_box
  isolation::CalibrationCounts counts;
  CountEpisode(r, "test", &counts);
  const isolation::TypeCounts& v = counts.counts(FailureType::kVision);
  EXPECT_EQ(v.detection[1].at("seen"), 2.0);  // red_box's model and blue_box's
  // blue_box: S at move-to-obj, F at the pick-up (the onset), F in the look; red_box F -> F.
  EXPECT_EQ(v.by_action.at("pick-up").transitions_into[0][1], 1.0);
  EXPECT_EQ(v.by_action.at("pick-up").transitions_into[1][1], 1.0);
  EXPECT_EQ(v.by_action.at("observe").transitions_into[1][1], 1.0);
  EXPECT_EQ(v.by_action.at("observe").transitions_into[0][1], 0.0);
  // No tick of its own there: the pick-up's emissions are red_box's two.
  EXPECT_EQ(v.by_action.at("pick-up").emissions[1][3], 2.0);
  // Named but related already (red_box): no second node.
  r.detection->object = "red_box";
  isolation::CalibrationCounts again;
  CountEpisode(r, "test", &again);
  EXPECT_EQ(again.counts(FailureType::kVision).detection[1].at("seen"), 1.0);
}

TEST(CalibrateCounts, TheStepAfterThePlanIsTheDiagnosticLook) {
  record::EpisodeRecord r = Record();
  r.features.push_back({2, {0.7}, {{"Vision(red_box)", "2"}}});
  isolation::CalibrationCounts counts;
  CountEpisode(r, "test", &counts);
  EXPECT_EQ(counts.counts(FailureType::kVision).by_action.at("observe").emissions[1][2], 1.0);
  r.features.back().action_index = 3;
  EXPECT_THROW(CountEpisode(r, "test", &counts), InputError);
}

TEST(CalibrateCounts, RunsStartAtEachActionAndAtEachSymbolChange) {
  isolation::CalibrationCounts counts;
  CountEpisode(Record(), "test", &counts);
  // Vision: red_box "11|33" then "33" (a new action starts a run), blue_box "1111":
  // 2 + 1 + 1 runs over 10 ticks. ExternalEvent "1111": 1 run.
  EXPECT_EQ(counts.counts(FailureType::kVision).runs, 4.0);
  EXPECT_EQ(counts.counts(FailureType::kExternal).runs, 1.0);
}

TEST(CalibrateCounts, MalformedRecordsAreErrorsNamingWhere) {
  isolation::CalibrationCounts counts;
  record::EpisodeRecord r = Record();
  r.features[0].models["Vision(red_box)"] = "1193";  // 9: outside Vision's alphabet
  EXPECT_THROW(CountEpisode(r, "runs/x.jsonl:3", &counts), InputError);
  r = Record();
  r.features[0].models["Telepathy"] = "1111";
  try {
    CountEpisode(r, "runs/x.jsonl:3", &counts);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs/x.jsonl:3: unknown model 'Telepathy'"), std::string::npos) << e.what();
  }
}

// The probability maps: fitted on the records re-isolated with the new tables, whatever maps
// the base had, one pair per candidate labelled by the manifested faults, paper's and flat's
// scores conditioned on some model having failed (recomputed here from Reisolate and
// isolation::FitProbabilityMap).
TEST(CalibrateFromRecords, FitsEachIsolatorsMapOnTheRecordsReisolatedWithTheNewTables) {
  const std::string records = faultline::testing::SourcePath("tests/data/records/def_look2_sample.jsonl");
  isolation::IsolatorParams base =
      isolation::LoadParamsFile(faultline::testing::SourcePath("tests/data/records/def_look2_sample.params.yaml"));
  const CalibrationRun run = CalibrateFromRecords({records}, base, 1.0, true);
  base.probability_maps.exact = {3.0, 2.0};  // the base's maps do not carry over
  EXPECT_EQ(CalibrateFromRecords({records}, base, 1.0, true).result.params.probability_maps,
            run.result.params.probability_maps);

  isolation::IsolatorParams tables = run.result.params;
  tables.probability_maps = {};
  std::map<std::string, std::pair<std::vector<double>, std::vector<int>>> pairs;
  int detected = 0;
  for (const record::EpisodeRecord& r : record::ReadRecordsFile(records)) {
    const auto isolation = Reisolate(r, tables, "test");
    if (!isolation) continue;
    ++detected;
    std::set<std::string> causes;
    for (const record::FaultTruth& f : r.faults) {
      if (f.manifested) causes.insert(record::FaultModelName(f.type, f.target));
    }
    for (const char* name : {"exact", "paper", "flat"}) {
      // paper's and flat's scores are conditioned on some model having failed, episode by
      // episode; exact's score is conditioned by the isolator itself.
      const bool conditioned = std::string(name) != "exact";
      double none = 1.0;
      for (const record::Candidate& c : isolation->isolators.at(name)) none *= 1.0 - c.probability;
      for (const record::Candidate& c : isolation->isolators.at(name)) {
        pairs[name].first.push_back(conditioned && none < 1.0 ? std::min(1.0, c.probability / (1.0 - none)) : c.probability);
        pairs[name].second.push_back(causes.count(c.model) ? 1 : 0);
      }
    }
  }
  ASSERT_GE(detected, 3);
  for (const char* name : {"exact", "paper", "flat"}) {
    auto want = isolation::FitProbabilityMap(pairs[name].first, pairs[name].second);
    const isolation::ProbabilityMap got = *run.result.params.probability_maps.Find(name);
    if (want) {
      want->conditioned = std::string(name) != "exact";
      EXPECT_EQ(got, *want) << name;
    } else {
      EXPECT_EQ(got, isolation::ProbabilityMap{}) << name;
    }
    EXPECT_NE(run.header.find(fmt::format("probability_maps.{}: {} pairs", name, pairs[name].first.size())),
              std::string::npos)
        << run.header;
  }
  EXPECT_NE(run.result.params.probability_maps, isolation::ProbabilityMaps{});
}

// A campaign's workers write records in the order they finish: the same records written in
// another order calibrate the same parameters, maps included, bit for bit.
TEST(CalibrateFromRecords, TheOrderTheRecordsWereWrittenInDoesNotMatter) {
  const std::string records = faultline::testing::SourcePath("tests/data/records/def_look2_sample.jsonl");
  const isolation::IsolatorParams base =
      isolation::LoadParamsFile(faultline::testing::SourcePath("tests/data/records/def_look2_sample.params.yaml"));
  std::vector<std::string> lines;
  std::ifstream in(records);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 3u);
  const std::string reversed = faultline::testing::MakeTempDir("calibrate_order") + "/episodes.jsonl";
  {
    std::ofstream out(reversed);
    for (auto it = lines.rbegin(); it != lines.rend(); ++it) out << *it << "\n";
  }
  const CalibrationRun a = CalibrateFromRecords({records}, base, 1.0, true);
  const CalibrationRun b = CalibrateFromRecords({reversed}, base, 1.0, true);
  EXPECT_EQ(a.result.params.probability_maps, b.result.params.probability_maps);
  EXPECT_EQ(isolation::WriteParams(a.result.params, a.header), isolation::WriteParams(b.result.params, b.header));
}

}  // namespace
}  // namespace faultline::scoring
