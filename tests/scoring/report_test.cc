// Scoring of campaigns against hand-built records whose matrices, metrics and
// calibration are counted by hand in the comments.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "faultline/common/input_error.h"
#include "faultline/record/episode_record.h"
#include "faultline/scoring/plots.h"
#include "faultline/scoring/report.h"
#include "faultline/scoring/scoring.h"
#include "test_paths.h"

namespace faultline::scoring {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

// Sums of at most 16 products of one-decimal numbers: rounding stays below 1e-15 each;
// 1e-12 is far above that and far below any digit a report prints.
constexpr double kTol = 1e-12;

// A started fault, onset at action 0. Records without actions (most below) have no
// consequence; the diagnosis tests add actions and pass the consequence's action.
json Fault(const std::string& type, const std::string& target, bool manifested,
           const json& consequence_action = nullptr, double start_s = 0.5, bool started = true) {
  return {{"type", type},
          {"target", target},
          {"mode", "m"},
          {"onset_action", 0},
          {"onset_time_s", 0.0},
          {"persistent", true},
          {"duration_s", 1.0},
          {"intensity", 1},
          {"started", started},
          {"start_s", start_s},
          {"manifested", manifested},
          {"manifested_s", manifested ? json(start_s) : json(nullptr)},
          {"consequence", !consequence_action.is_null()},
          {"consequence_action", consequence_action}};
}

// Candidates in the order Vision(red_box), Gripper(Robot), Localization(Robot), ExternalEvent.
json Candidates(double vision, double gripper, double localization, double external) {
  return json::array(
      {{{"model", "Vision(red_box)"}, {"type", "vision"}, {"target", "red_box"}, {"probability", vision}, {"calibrated", vision}, {"onset_action", nullptr}},
       {{"model", "Gripper(Robot)"}, {"type", "gripper"}, {"target", "robot"}, {"probability", gripper}, {"calibrated", gripper}, {"onset_action", nullptr}},
       {{"model", "Localization(Robot)"}, {"type", "localization"}, {"target", "robot"}, {"probability", localization}, {"calibrated", localization}, {"onset_action", nullptr}},
       {{"model", "ExternalEvent"}, {"type", "external"}, {"target", "robot"}, {"probability", external}, {"calibrated", external}, {"onset_action", nullptr}}});
}

// A scored record; `candidates` null means no detection. Every isolator gets the same
// list unless `per_isolator` overrides one.
json Record(int episode, const std::vector<json>& faults, const json& candidates,
            const json& onset_to_detection_s = nullptr, const std::map<std::string, json>& per_isolator = {},
            const std::string& status = "failed") {
  json r = {{"schema", record::kEpisodeSchema},
            {"version", "test"},
            {"scenario", "pick_red"},
            {"source", "pick_red.yaml"},
            {"control", "perceived"},
            {"episode", episode},
            {"seed", episode},
            {"status", status},
            {"invalid_reason", ""},
            {"faults", json(faults)},
            {"actions", json::array()},
            {"objects", json::array()},
            {"features", json::array()},
            {"sim_time_s", 0.0},
            {"wall_time_s", 0.0},
            {"ticks", 0}};
  if (candidates.is_null()) {
    r["detection"] = nullptr;
    r["isolation"] = nullptr;
  } else {
    r["detection"] = {{"action_index", 1}, {"action", "pick(red_box)"}, {"time_s", 3.0}, {"reason", "r"}, {"check", "effect"}};
    json isolation = {{"threshold", 0.5}};
    for (const std::string& name : kReportIsolators) {
      const auto it = per_isolator.find(name);
      isolation[name] = it == per_isolator.end() ? candidates : it->second;
    }
    // The learned baseline's list only when given (records made without a forest have none).
    if (const auto it = per_isolator.find(record::kForestIsolator); it != per_isolator.end()) {
      isolation[record::kForestIsolator] = it->second;
    }
    isolation["at_detection"] = nullptr;  // no diagnostic look
    r["isolation"] = isolation;
  }
  r["latency"] = {{"onset_to_detection_s", onset_to_detection_s}};
  return r;
}

// The hand-built records above, read as every reader reads them (record::FromJson).
ReportSummary WriteReport(const std::string& dir, const std::vector<json>& records) {
  std::vector<record::EpisodeRecord> typed;
  for (std::size_t i = 0; i < records.size(); ++i) {
    typed.push_back(record::FromJson(records[i], "record " + std::to_string(i + 1)));
  }
  return scoring::WriteReport(dir, typed);
}

// Six episodes, threshold 0.5, the same lists for every isolator:
//   E1 truth Vision(red_box), lists V .7 G .2 L .1 X 0  -> vision (passes)
//   E2 truth Gripper,         lists V .3 G .6 L .1 X 0  -> gripper
//   E3 truth Gripper,         lists V .8 G .1 L .1 X 0  -> vision (wrong)
//   E4 no fault, no detection                            -> none
//   E5 no fault, detected,    lists V .2 G .1 L .4 X .3 -> none passes, top L alone -> localization
//   E6 truth Localization, no detection                  -> none
std::vector<json> SixEpisodes() {
  return {Record(1, {Fault("vision", "red_box", true)}, Candidates(0.7, 0.2, 0.1, 0.0), 2.0),
          Record(2, {Fault("gripper", "robot", true)}, Candidates(0.3, 0.6, 0.1, 0.0), 4.0),
          Record(3, {Fault("gripper", "robot", true)}, Candidates(0.8, 0.1, 0.1, 0.0), 9.0),
          Record(4, {}, nullptr, nullptr, {}, "succeeded"),
          Record(5, {}, Candidates(0.2, 0.1, 0.4, 0.3)),
          Record(6, {Fault("localization", "robot", true)}, nullptr)};
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json ReadJson(const std::string& path) { return json::parse(ReadText(path)); }

void WriteLines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::binary);
  for (const std::string& line : lines) out << line << "\n";
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = faultline::testing::MakeTempDir("report"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

TEST_F(ReportTest, ClassConfusionCsvMatchesHandCount) {
  WriteReport(dir_, SixEpisodes());
  // Rows truth, columns prediction: none row E4 -> none, E5 -> localization; vision row
  // E1; gripper row E2 -> gripper, E3 -> vision; localization row E6 -> none.
  EXPECT_EQ(ReadText(Path("confusion_exact_class.csv")),
            "truth\\prediction,none,vision,gripper,localization,external,multiple\n"
            "none,1,0,0,1,0,0\n"
            "vision,0,1,0,0,0,0\n"
            "gripper,0,1,1,0,0,0\n"
            "localization,1,0,0,0,0,0\n"
            "external,0,0,0,0,0,0\n"
            "multiple,0,0,0,0,0,0\n");
}

TEST_F(ReportTest, InstanceConfusionCsvListsModelsBetweenNoneAndMultiple) {
  WriteReport(dir_, SixEpisodes());
  EXPECT_EQ(ReadText(Path("confusion_flat_instance.csv")),
            "truth\\prediction,none,Vision(red_box),Gripper(Robot),Localization(Robot),ExternalEvent,multiple\n"
            "none,1,0,0,1,0,0\n"
            "Vision(red_box),0,1,0,0,0,0\n"
            "Gripper(Robot),0,1,1,0,0,0\n"
            "Localization(Robot),1,0,0,0,0,0\n"
            "ExternalEvent,0,0,0,0,0,0\n"
            "multiple,0,0,0,0,0,0\n");
}

TEST_F(ReportTest, PrecisionRecallF1AndMacroF1MatchHandCount) {
  WriteReport(dir_, SixEpisodes());
  const json m = ReadJson(Path("metrics.json"))["isolators"]["paper"];
  const json& per = m["class"]["per_label"];
  // none: tp 1 (E4), support 2 (E4 E5), predicted 2 (E4 E6): P 1/2, R 1/2, F1 1/2.
  EXPECT_NEAR(per["none"]["precision"].get<double>(), 0.5, kTol);
  EXPECT_NEAR(per["none"]["recall"].get<double>(), 0.5, kTol);
  EXPECT_NEAR(per["none"]["f1"].get<double>(), 0.5, kTol);
  // vision: tp 1, support 1, predicted 2 (E1 E3): P 1/2, R 1, F1 2*1/(2+1+0) = 2/3.
  EXPECT_NEAR(per["vision"]["precision"].get<double>(), 0.5, kTol);
  EXPECT_NEAR(per["vision"]["recall"].get<double>(), 1.0, kTol);
  EXPECT_NEAR(per["vision"]["f1"].get<double>(), 2.0 / 3.0, kTol);
  // gripper: tp 1, support 2, predicted 1: P 1, R 1/2, F1 2/(2+0+1) = 2/3.
  EXPECT_NEAR(per["gripper"]["precision"].get<double>(), 1.0, kTol);
  EXPECT_NEAR(per["gripper"]["recall"].get<double>(), 0.5, kTol);
  EXPECT_NEAR(per["gripper"]["f1"].get<double>(), 2.0 / 3.0, kTol);
  // localization: tp 0, support 1 (E6), predicted 1 (E5): all 0, all defined.
  EXPECT_EQ(per["localization"]["f1"].get<double>(), 0.0);
  EXPECT_TRUE(per["localization"]["zero_division"].empty());
  // external and multiple never occur: 0 and flagged.
  EXPECT_EQ(per["external"]["zero_division"], json::array({"precision", "recall", "f1"}));
  EXPECT_EQ(per["multiple"]["precision"].get<double>(), 0.0);
  // Macro over the four labels that occur: (1/2 + 2/3 + 2/3 + 0) / 4 = 11/24.
  EXPECT_NEAR(m["macro_f1"].get<double>(), 11.0 / 24.0, kTol);
  EXPECT_EQ(m["class"]["macro_f1_labels"], json::array({"none", "vision", "gripper", "localization"}));
  // Accuracy: E1 E2 E4 right of 6.
  EXPECT_NEAR(m["accuracy"].get<double>(), 0.5, kTol);
}

TEST_F(ReportTest, DetectionFalseAlarmTopTwoAndTimeToIsolationMatchHandCount) {
  WriteReport(dir_, SixEpisodes());
  const json m = ReadJson(Path("metrics.json"))["isolators"]["exact"];
  // Manifested faults E1 E2 E3 E6, detected 3; fault-free E4 E5, detected 1.
  EXPECT_NEAR(m["detection_rate"].get<double>(), 0.75, kTol);
  EXPECT_NEAR(m["false_alarm_rate"].get<double>(), 0.5, kTol);
  // Single faults E1 E2 E3 E6: class right E1 E2.
  EXPECT_EQ(m["single_fault"]["episodes"], 4);
  EXPECT_NEAR(m["single_fault"]["class_accuracy"].get<double>(), 0.5, kTol);
  // Top-2: E1 {V, G} hit; E2 {G, V} hit; E3 V first, then G and L tied for one place:
  // a random tie break keeps G half the time -> 1/2; E6 undetected -> 0. (1+1+.5+0)/4.
  EXPECT_NEAR(m["top2_accuracy"]["value"].get<double>(), 0.625, kTol);
  // Onset to detection of detected manifested faults: 2, 4, 9 s. Mean 5, median 4,
  // p90 at position 0.9 * 2 = 1.8: 4 + 0.8 * (9 - 4) = 8.
  EXPECT_EQ(m["time_to_detection_s"]["count"], 3);
  EXPECT_NEAR(m["time_to_detection_s"]["mean"].get<double>(), 5.0, kTol);
  EXPECT_NEAR(m["time_to_detection_s"]["median"].get<double>(), 4.0, kTol);
  EXPECT_NEAR(m["time_to_detection_s"]["p90"].get<double>(), 8.0, kTol);
}

TEST_F(ReportTest, BrierAndEceMatchHandCount) {
  WriteReport(dir_, SixEpisodes());
  const json c = ReadJson(Path("metrics.json"))["isolators"]["relation_only"]["calibration"];
  // 16 pairs from E1 E2 E3 E5 (4 candidates each). Squared errors:
  //   E1 (V true): .09 .04 .01 0 = .14     E2 (G true): .16 .09 .01 0 = .26
  //   E3 (G true): V .64 G .81 L .01 0 = 1.46     E5 (none): .04 .01 .16 .09 = .30
  // Brier = 2.16 / 16 = 0.135.
  EXPECT_EQ(c["pairs"], 16);
  EXPECT_NEAR(c["brier"].get<double>(), 0.135, kTol);
  // Bins: 0.0 n3 gap 0; 0.1 n5 (E3's G true) mean .1 obs .2 gap .1; 0.2 n2 gap .2;
  // 0.3 n2 gap .3; 0.4 n1 gap .4; 0.6 n1 (true) gap .4; 0.7 n1 (true) gap .3;
  // 0.8 n1 (false) gap .8. ECE = (0 + .5 + .4 + .6 + .4 + .4 + .3 + .8) / 16 = 3.4 / 16.
  EXPECT_NEAR(c["ece"].get<double>(), 3.4 / 16.0, kTol);
  EXPECT_EQ(c["bins"][1]["count"], 5);
  EXPECT_NEAR(c["bins"][1]["observed_frequency"].get<double>(), 0.2, kTol);
  EXPECT_TRUE(c["bins"][5]["mean_probability"].is_null());  // empty bin
}

// Brier and ECE read the calibrated probabilities; the ECE of the score reads the scores. One
// record, relation_only's list the one above with calibrated values of its own.
TEST_F(ReportTest, CalibrationReadsTheCalibratedProbabilityAndTheScoreSeparately) {
  json list = Candidates(0.9, 0.1, 0.0, 0.0);  // Vision true
  list[0]["calibrated"] = 0.6;
  list[1]["calibrated"] = 0.3;
  WriteReport(dir_, {Record(1, {Fault("vision", "red_box", true)}, Candidates(0.5, 0.5, 0.0, 0.0), 1.0,
                            {{"relation_only", list}})});
  const json c = ReadJson(Path("metrics.json"))["isolators"]["relation_only"]["calibration"];
  // Calibrated: (.6, 1) (.3, 0) (0, 0) (0, 0): Brier (.16 + .09) / 4; ECE (.4 + .3) / 4.
  EXPECT_NEAR(c["brier"].get<double>(), 0.25 / 4.0, kTol);
  EXPECT_NEAR(c["ece"].get<double>(), 0.7 / 4.0, kTol);
  // Scores: (.9, 1) (.1, 0) (0, 0) (0, 0): Brier (.01 + .01) / 4; ECE (.1 + .1) / 4.
  EXPECT_NEAR(c["score_brier"].get<double>(), 0.02 / 4.0, kTol);
  EXPECT_NEAR(c["score_ece"].get<double>(), 0.2 / 4.0, kTol);
}

TEST(ReportCalibration, TopBinIncludesProbabilityOne) {
  // (1, 1) and (0.95, 0): both in [0.9, 1]; mean p .975, obs .5, ECE .475;
  // Brier (0 + .9025) / 2.
  const internal::Calibration c = internal::ComputeCalibration({{1.0, 1}, {0.95, 0}});
  EXPECT_EQ(c.bins[9].count, 2);
  EXPECT_NEAR(c.ece, 0.475, kTol);
  EXPECT_NEAR(c.brier, 0.45125, kTol);
}

TEST(ReportCalibration, TheEceIntervalResamplesWholeEpisodes) {
  // Two episodes: a resample is AA, AB (twice as likely) or BB, each with probability >= 1/4,
  // far above the 2.5% tails of 2000 draws, so the percentile interval is the least and the
  // largest of their ECEs (enumerated here). Episode A: (0.9, 1) (0.2, 0); B: (0.6, 0).
  const std::vector<std::pair<double, int>> a = {{0.9, 1}, {0.2, 0}};
  const std::vector<std::pair<double, int>> b = {{0.6, 0}};
  const auto ece = [](std::vector<std::pair<double, int>> pairs) { return internal::ComputeCalibration(pairs).ece; };
  std::vector<std::pair<double, int>> ab = a;
  ab.insert(ab.end(), b.begin(), b.end());
  const double aa = ece({a[0], a[1], a[0], a[1]}), mixed = ece(ab), bb = ece({b[0], b[0]});
  // Tolerance: the same pairs summed in another order (a few ulps of values below 1).
  const internal::Interval i = internal::EceInterval({a, b});
  EXPECT_NEAR(i.lower, std::min({aa, mixed, bb}), 1e-15);
  EXPECT_NEAR(i.upper, std::max({aa, mixed, bb}), 1e-15);
  EXPECT_LT(i.lower + 0.1, i.upper);  // the three differ: the interval is not a point
  // Episodes alike: no spread. Without pairs: NaN. The same call, the same interval.
  const internal::Interval same = internal::EceInterval({a, a, a});
  EXPECT_NEAR(same.lower, ece(a), 1e-15);
  EXPECT_NEAR(same.upper, ece(a), 1e-15);
  EXPECT_TRUE(std::isnan(internal::EceInterval({{}, {}}).lower));
  const internal::Interval again = internal::EceInterval({a, b});
  EXPECT_EQ(again.lower, i.lower);
  EXPECT_EQ(again.upper, i.upper);
}

TEST(ReportMcNemar, ExactPValuesMatchBinomialSums) {
  // b 0, c 5: 2 * C(5,0) / 2^5 = 0.0625. b 1, c 4: 2 * (1 + 5) / 32 = 0.375.
  // b 3, c 3: 2 * (1 + 6 + 15 + 20) / 64 > 1 -> 1. No disagreement -> 1.
  // Tolerance: a handful of exp(lgamma) terms, each within ~1e-14 relative.
  EXPECT_NEAR(internal::McNemarExactP(0, 5), 0.0625, 1e-12);
  EXPECT_NEAR(internal::McNemarExactP(4, 1), 0.375, 1e-12);
  EXPECT_EQ(internal::McNemarExactP(3, 3), 1.0);
  EXPECT_EQ(internal::McNemarExactP(0, 0), 1.0);
}

TEST(ReportPredict, TopTiedAcrossClassesBelowThresholdIsMultiple) {
  // The relation table's uniform output: nobody reaches 0.5, V and G share the top.
  const std::vector<internal::Candidate> ranked = {
      {"Vision(red_box)", "vision", 0.4}, {"Gripper(Robot)", "gripper", 0.4}, {"ExternalEvent", "external", 0.2}};
  const internal::Prediction p = internal::Predict(ranked, 0.5, true);
  EXPECT_EQ(p.label.class_label, "multiple");
  EXPECT_EQ(p.label.instance_label, "multiple");
  EXPECT_TRUE(p.from_tie);
}

TEST(ReportPredict, TopTiedWithinOneClassKeepsClassButNotInstance) {
  const std::vector<internal::Candidate> ranked = {
      {"Vision(a)", "vision", 0.4}, {"Vision(b)", "vision", 0.4}, {"Gripper(Robot)", "gripper", 0.2}};
  const internal::Prediction p = internal::Predict(ranked, 0.5, true);
  EXPECT_EQ(p.label.class_label, "vision");
  EXPECT_EQ(p.label.instance_label, "multiple");
}

TEST(ReportPredict, TieBelowTheTopDoesNotMatter) {
  const std::vector<internal::Candidate> ranked = {
      {"Vision(a)", "vision", 0.45}, {"Gripper(Robot)", "gripper", 0.275}, {"ExternalEvent", "external", 0.275}};
  const internal::Prediction p = internal::Predict(ranked, 0.5, true);
  EXPECT_EQ(p.label.instance_label, "Vision(a)");
  EXPECT_FALSE(p.from_tie);
}

TEST(ReportPredict, AllCandidatesAtOrAboveThresholdArePredicted) {
  const std::vector<internal::Candidate> ranked = {{"Vision(a)", "vision", 0.5}, {"Gripper(Robot)", "gripper", 0.5}};
  const internal::Prediction p = internal::Predict(ranked, 0.5, true);
  EXPECT_EQ(p.label.class_label, "multiple");
  EXPECT_FALSE(p.from_tie);  // both passed; no tie break was needed
  EXPECT_EQ(internal::Predict(ranked, 0.5, false).label.class_label, "none");
}

TEST_F(ReportTest, RelationTableUniformOutputScoresMultipleAndIsCounted) {
  // Truth Vision(red_box); exact is sure, relation_only spreads 1/3 over V, G and L.
  const double third = 1.0 / 3.0;
  const std::vector<json> records = {Record(1, {Fault("vision", "red_box", true)}, Candidates(0.9, 0.05, 0.05, 0.0),
                                            1.0, {{"relation_only", Candidates(third, third, third, 0.0)}})};
  const ReportSummary s = WriteReport(dir_, records);
  const json m = ReadJson(Path("metrics.json"))["isolators"];
  EXPECT_EQ(m["relation_only"]["class"]["counts"][1][5], 1);  // vision row, multiple column
  EXPECT_EQ(m["relation_only"]["tied_predictions"], 1);
  EXPECT_EQ(m["exact"]["class"]["counts"][1][1], 1);
  // Top-2 of the uniform list: 2 of 3 tied models kept at random, 1 of them vision:
  // 1 - C(2,2)/C(3,2) = 2/3.
  EXPECT_NEAR(m["relation_only"]["top2_accuracy"]["value"].get<double>(), 2.0 / 3.0, kTol);
  EXPECT_NEAR(s.isolators.at("relation_only").single_fault_accuracy, 0.0, kTol);
  EXPECT_EQ(s.best_isolator, "exact");  // exact, paper, flat tie; the first in report order
}

TEST_F(ReportTest, UnmanifestedFaultsCountAsNoneAndAreListed) {
  // E1: a gripper fault that never manifested, yet detected and blamed on the gripper.
  // E2: an unmanifested vision fault, not detected.
  const std::vector<json> records = {Record(1, {Fault("gripper", "robot", false)}, Candidates(0.1, 0.8, 0.1, 0.0)),
                                     Record(2, {Fault("vision", "red_box", false)}, nullptr)};
  const ReportSummary s = WriteReport(dir_, records);
  EXPECT_EQ(s.unmanifested, 2);
  const json m = ReadJson(Path("metrics.json"));
  EXPECT_EQ(m["episodes"]["unmanifested"], json({{"count", 2}, {"detected", 1}}));
  const json& exact = m["isolators"]["exact"];
  EXPECT_EQ(exact["class"]["counts"][0], json::array({1, 0, 1, 0, 0, 0}));  // none row: none 1, gripper 1
  EXPECT_NEAR(exact["false_alarm_rate"].get<double>(), 0.5, kTol);
  EXPECT_TRUE(exact["detection_rate"].is_null());  // no manifested fault at all
  // Calibration: the unmanifested gripper model is not a manifested fault: every
  // indicator is 0, Brier = (.01 + .64 + .01 + 0) / 4.
  EXPECT_NEAR(exact["calibration"]["brier"].get<double>(), 0.165, kTol);
}

TEST_F(ReportTest, ExcludedStatusesAreCountedNotScored) {
  std::vector<json> records = SixEpisodes();
  records.push_back(Record(7, {}, nullptr, nullptr, {}, "crashed"));
  records.push_back(Record(8, {Fault("gripper", "robot", false)}, nullptr, nullptr, {}, "timeout"));
  records.push_back(Record(9, {Fault("vision", "red_box", true)}, nullptr, nullptr, {}, "invalid"));
  const ReportSummary s = WriteReport(dir_, records);
  EXPECT_EQ(s.records, 9);
  EXPECT_EQ(s.scored, 6);
  EXPECT_EQ(s.excluded, 3);
  const json m = ReadJson(Path("metrics.json"));
  EXPECT_EQ(m["episodes"]["excluded"], json({{"total", 3}, {"crashed", 1}, {"timeout", 1}, {"invalid", 1}}));
  int total = 0;
  for (const auto& row : m["isolators"]["exact"]["class"]["counts"]) {
    for (const auto& c : row) total += c.get<int>();
  }
  EXPECT_EQ(total, 6);
}

TEST_F(ReportTest, TwoManifestedFaultsOfDifferentClassesAreMultiple) {
  const std::vector<json> records = {
      Record(1, {Fault("vision", "red_box", true), Fault("gripper", "robot", true)}, Candidates(0.6, 0.3, 0.1, 0.0)),
      // Two vision faults on different objects: one class, two models.
      Record(2, {Fault("vision", "red_box", true), Fault("vision", "blue_box", true)}, nullptr)};
  WriteReport(dir_, records);
  const json m = ReadJson(Path("metrics.json"));
  EXPECT_EQ(m["episodes"]["truth_classes"]["multiple"], 1);
  EXPECT_EQ(m["episodes"]["truth_classes"]["vision"], 1);
  EXPECT_EQ(m["episodes"]["single_fault"], 0);
  const json& instance = m["isolators"]["exact"]["instance"];
  const std::vector<std::string> labels = instance["labels"].get<std::vector<std::string>>();
  EXPECT_EQ(labels.front(), "none");
  EXPECT_EQ(labels[1], "Vision(blue_box)");
  EXPECT_EQ(labels.back(), "multiple");
  EXPECT_EQ(instance["per_label"]["multiple"]["support"], 2);
}

TEST_F(ReportTest, WorkerMemoryIsSummarisedPerWorker) {
  // Worker 11 runs 150 episodes: 100 MB after the 1st, 110 MB after the 100th, 111.1 MB
  // after the last (+1.0%); worker 12 runs 2 (no 100th). Records without the field (E0)
  // are skipped; record order does not matter.
  std::vector<json> records;
  json plain = Record(0, {}, nullptr, nullptr, {}, "succeeded");
  records.push_back(plain);
  for (int k = 150; k >= 1; --k) {
    json r = Record(k, {}, nullptr, nullptr, {}, "succeeded");
    const long kb = k == 1 ? 102400 : k < 150 ? 112640 : 113766;  // 100, 110, 111.1 MB
    r["worker"] = {{"pid", 11}, {"episode_in_worker", k}, {"rss_kb", kb}};
    records.push_back(r);
  }
  for (int k = 1; k <= 2; ++k) {
    json r = Record(200 + k, {}, nullptr, nullptr, {}, "succeeded");
    r["worker"] = {{"pid", 12}, {"episode_in_worker", k}, {"rss_kb", 90000 + k}};
    records.push_back(r);
  }
  WriteReport(dir_, records);
  const json w = ReadJson(Path("metrics.json"))["workers"];
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], json({{"pid", 11}, {"episodes", 150}, {"rss_kb_first", 102400}, {"rss_kb_at_100", 112640},
                        {"rss_kb_last", 113766}}));
  EXPECT_EQ(w[1], json({{"pid", 12}, {"episodes", 2}, {"rss_kb_first", 90001}, {"rss_kb_at_100", nullptr},
                        {"rss_kb_last", 90002}}));
  const std::string md = ReadText(Path("report.md"));
  EXPECT_NE(md.find("| 11 | 150 | 100.0 MB | 110.0 MB | 111.1 MB | +1.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 12 | 2 | 87.9 MB | - | 87.9 MB | - |"), std::string::npos) << md;
}

TEST_F(ReportTest, SaysWhichControlModeRanAndWhenModesAreMixed) {
  WriteReport(dir_, SixEpisodes());
  EXPECT_EQ(ReadJson(Path("metrics.json"))["episodes"]["control"], json({{"perceived", 6}}));
  std::string md = ReadText(Path("report.md"));
  EXPECT_NE(md.find("Control: perceived (6)."), std::string::npos) << md;
  std::vector<json> records = SixEpisodes();
  records[0]["control"] = "oracle";
  WriteReport(dir_, records);
  EXPECT_EQ(ReadJson(Path("metrics.json"))["episodes"]["control"], json({{"oracle", 1}, {"perceived", 5}}));
  md = ReadText(Path("report.md"));
  EXPECT_NE(md.find("Control: oracle (1), perceived (5) (mixed: the scores below pool both modes)."), std::string::npos)
      << md;
}

TEST_F(ReportTest, PngsDecodeWithTheDocumentedSize) {
  WriteReport(dir_, SixEpisodes());
  for (const std::string& name : kReportIsolators) {
    for (const char* level : {"class", "instance"}) {
      const cv::Mat image = cv::imread(Path("confusion_" + name + "_" + std::string(level) + ".png"), cv::IMREAD_COLOR);
      ASSERT_FALSE(image.empty()) << name << " " << level;
      // 6 labels, 90 px cells: 220 + 6 * 90 = 760 wide, 240 + 540 = 780 high.
      EXPECT_EQ(image.cols, 760);
      EXPECT_EQ(image.rows, 780);
    }
    const cv::Mat reliability = cv::imread(Path("reliability_" + name + ".png"), cv::IMREAD_COLOR);
    ASSERT_FALSE(reliability.empty());
    EXPECT_EQ(reliability.cols, 600);
    EXPECT_EQ(reliability.rows, 560);
  }
}

TEST_F(ReportTest, LargeInstanceMatrixUsesSmallerCells) {
  // Six Vision models + 3 robot models + none + multiple = 11 labels, 60 px cells:
  // 220 + 660 = 880 wide, 240 + 660 = 900 high.
  json list = json::array();
  for (const char* o : {"a", "b", "c", "d", "e", "f"}) {
    list.push_back({{"model", std::string("Vision(") + o + ")"},
                    {"type", "vision"},
                    {"target", o},
                    {"probability", 0.1},
                    {"calibrated", 0.1},
                    {"onset_action", nullptr}});
  }
  list.push_back({{"model", "Gripper(Robot)"},
                  {"type", "gripper"},
                  {"target", "robot"},
                  {"probability", 0.4},
                  {"calibrated", 0.4},
                  {"onset_action", nullptr}});
  WriteReport(dir_, {Record(1, {Fault("gripper", "robot", true)}, list)});
  const cv::Mat image = cv::imread(Path("confusion_exact_instance.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 880);
  EXPECT_EQ(image.rows, 900);
}

TEST_F(ReportTest, WritesReportMarkdownWithImagesAndNoTemporaryFiles) {
  const ReportSummary s = WriteReport(dir_, SixEpisodes());
  const std::string md = ReadText(Path("report.md"));
  EXPECT_NE(md.find("![exact class confusion](confusion_exact_class.png)"), std::string::npos);
  EXPECT_NE(md.find("| `relation_only` |"), std::string::npos);
  EXPECT_NE(md.find("could not discriminate"), std::string::npos);
  EXPECT_EQ(s.files.back(), Path("report.md"));
  // 4 isolators x (2 CSV + 2 heatmaps + 1 reliability) + metrics.json + report.html + report.md.
  EXPECT_EQ(s.files.size(), 23u);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
  }
}

TEST_F(ReportTest, ReportDirectoryReadsEpisodesJsonl) {
  std::vector<std::string> lines;
  for (const json& r : SixEpisodes()) lines.push_back(r.dump());
  lines.insert(lines.begin() + 2, "");  // blank lines are skipped
  WriteLines(Path("episodes.jsonl"), lines);
  const ReportSummary s = ReportDirectory(dir_);
  EXPECT_EQ(s.scored, 6);
  EXPECT_TRUE(fs::exists(Path("report.md")));
}

TEST_F(ReportTest, DuplicatedEpisodeIsRefusedNotScoredTwice) {
  const std::vector<json> six = SixEpisodes();
  WriteLines(Path("episodes.jsonl"), {six[0].dump(), six[1].dump(), "", six[0].dump()});
  try {
    ReportDirectory(dir_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string want = "episodes.jsonl:4: episode " + six[0]["episode"].dump() + " is recorded twice (first at line 1)";
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(Path("report.md")));
}

TEST_F(ReportTest, SyntaxErrorNamesFileAndLine) {
  WriteLines(Path("episodes.jsonl"), {SixEpisodes()[0].dump(), "", "{\"status\": "});
  try {
    ReportDirectory(dir_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("episodes.jsonl:3:"), std::string::npos) << e.what();
  }
}

TEST_F(ReportTest, BadRecordNamesFileLineAndKey) {
  json bad = SixEpisodes()[0];
  bad["isolation"]["flat"][1]["probability"] = "high";
  WriteLines(Path("episodes.jsonl"), {SixEpisodes()[1].dump(), bad.dump()});
  try {
    ReportDirectory(dir_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("episodes.jsonl:2: isolation.flat[1].probability"), std::string::npos) << what;
  }
}

TEST_F(ReportTest, UnknownStatusAndNonObjectLinesAreErrors) {
  WriteLines(Path("episodes.jsonl"), {"[1, 2]"});
  EXPECT_THROW(ReportDirectory(dir_), InputError);
  json r = SixEpisodes()[0];
  r["status"] = "exploded";
  try {
    WriteReport(dir_, {r});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("record 1: status: unknown status 'exploded'"), std::string::npos)
        << e.what();
  }
}

TEST_F(ReportTest, EmptyDirectoryIsAClearError) {
  try {
    ReportDirectory(dir_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no episodes.jsonl"), std::string::npos) << e.what();
  }
  WriteLines(Path("episodes.jsonl"), {});
  try {
    ReportDirectory(dir_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no episode records"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WriteReport(dir_, std::vector<json>{}), InputError);
}

TEST_F(ReportTest, SummaryCountsTheScoredEpisodesAndSaysNaForEmptyRates) {
  std::ostringstream out;
  PrintReportSummary(WriteReport(dir_, SixEpisodes()), out);
  EXPECT_NE(out.str().find("6 scored"), std::string::npos) << out.str();
  // Only faulty episodes: no false-alarm rate to give.
  std::ostringstream faulty;
  PrintReportSummary(WriteReport(dir_, {SixEpisodes()[0]}), faulty);
  EXPECT_NE(faulty.str().find("false alarms on n/a"), std::string::npos) << faulty.str();
}

// --- Diagnosis metrics (DX competitions) ------------------------------------------------

json Action(const std::string& action, const std::string& truth, double start_s) {
  return {{"action", action}, {"status", "success"}, {"truth", truth},
          {"start_s", start_s}, {"end_s", start_s + 3.0}, {"reason", ""}};
}

// Two actions, move-to-obj then pick-up; the pick-up failed by the ground truth when
// `pick_failed`, which is then the consequence (action 1) of every started fault. A
// detection at `detect_s` with `candidates` unless they are null; wall time = episode s.
json DxRecord(int episode, const std::vector<json>& faults, bool pick_failed, const json& candidates = nullptr,
              double detect_s = 0.0, const std::map<std::string, json>& per_isolator = {}) {
  json r = Record(episode, faults, candidates, nullptr, per_isolator, candidates.is_null() ? "succeeded" : "failed");
  r["actions"] = json::array({Action("move-to-obj(red_box)", "success", 0.0),
                              Action("pick-up(red_box)", pick_failed ? "failure" : "success", 3.0)});
  if (!candidates.is_null()) r["detection"]["time_s"] = detect_s;
  r["wall_time_s"] = static_cast<double>(episode);
  return r;
}

// Ten episodes, threshold 0.5 (C = consequential, L = latent, U = unmanifested):
//   D1  vision C,  start 1, detected at 3 (2 s)  V .7              -> vision, right
//   D2  vision C,  start 1, not detected
//   D3  gripper C, start 2, detected at 6 (4 s)  V .8              -> vision, wrong
//   D4  gripper L, start 1, detected at 10 (9 s) G .6              -> gripper, right
//   D5  localization L, not detected
//   D6  external U, started at 1, detected at 5 anyway  X .9
//   D7  vision U, never started, not detected
//   D8, D10 fault-free, not detected; D9 fault-free, detected: V .55 G .55 (two pass)
// relation_only differs in D1 only: 1/3 each on V, G, L (none passes) -> multiple, wrong.
std::vector<json> TenEpisodes() {
  const double third = 1.0 / 3.0;
  return {DxRecord(1, {Fault("vision", "red_box", true, 1, 1.0)}, true, Candidates(0.7, 0.2, 0.1, 0.0), 3.0,
                   {{"relation_only", Candidates(third, third, third, 0.0)}}),
          DxRecord(2, {Fault("vision", "red_box", true, 1, 1.0)}, true),
          DxRecord(3, {Fault("gripper", "robot", true, 1, 2.0)}, true, Candidates(0.8, 0.1, 0.1, 0.0), 6.0),
          DxRecord(4, {Fault("gripper", "robot", true, nullptr, 1.0)}, false, Candidates(0.3, 0.6, 0.1, 0.0), 10.0),
          DxRecord(5, {Fault("localization", "robot", true, nullptr, 1.0)}, false),
          DxRecord(6, {Fault("external", "red_box", false, nullptr, 1.0)}, false, Candidates(0.0, 0.0, 0.1, 0.9), 5.0),
          DxRecord(7, {Fault("vision", "red_box", false, nullptr, 0.0, /*started=*/false)}, false),
          DxRecord(8, {}, false),
          DxRecord(9, {}, false, Candidates(0.55, 0.55, 0.0, 0.0), 4.0),
          DxRecord(10, {}, false)};
}

TEST(ReportWilson, MatchesNewcombesPublishedIntervals) {
  // Newcombe (1998), Stat. Med. 17:857, Table I, method 3 (score, no continuity
  // correction), printed to 4 decimals: hence the tolerance of half a unit in the 4th.
  const struct {
    int x, n;
    double lower, upper;
  } cases[] = {{81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 20, 0.0, 0.1611}, {1, 29, 0.0061, 0.1718}};
  for (const auto& c : cases) {
    const internal::Interval i = internal::WilsonInterval(c.x, c.n);
    EXPECT_NEAR(i.lower, c.lower, 5e-5) << c.x << "/" << c.n;
    EXPECT_NEAR(i.upper, c.upper, 5e-5) << c.x << "/" << c.n;
  }
}

TEST(ReportWilson, EndsAtZeroAndOneInClosedForm) {
  // At 0 of n the interval is [0, z^2 / (n + z^2)]; at n of n [n / (n + z^2), 1]. A few
  // operations on doubles near 1: 1e-15 is rounding.
  const double z2 = internal::kZ95 * internal::kZ95;
  const internal::Interval none = internal::WilsonInterval(0, 20), all = internal::WilsonInterval(20, 20);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, z2 / (20.0 + z2), 1e-15);
  EXPECT_NEAR(all.lower, 20.0 / (20.0 + z2), 1e-15);
  EXPECT_EQ(all.upper, 1.0);
  // Symmetric: x of n mirrors n - x of n.
  const internal::Interval a = internal::WilsonInterval(3, 11), b = internal::WilsonInterval(8, 11);
  EXPECT_NEAR(a.lower, 1.0 - b.upper, 1e-15);
  EXPECT_NEAR(a.upper, 1.0 - b.lower, 1e-15);
  EXPECT_TRUE(std::isnan(internal::WilsonInterval(0, 0).lower));
  // 0 of 7 is where the unguarded formula leaves 2.8e-17 of rounding.
  EXPECT_EQ(internal::WilsonInterval(0, 7).lower, 0.0);
}

TEST_F(ReportTest, DetectionOfConsequentialLatentAndUnmanifestedFaultsMatchesHandCount) {
  WriteReport(dir_, TenEpisodes());
  const json f = ReadJson(Path("metrics.json"))["diagnosis"]["faults"];
  // Consequential D1 D2 D3, detected D1 D3; latent D4 D5, detected D4; unmanifested D6
  // D7, detected D6 (D7 never started, so it cannot be).
  EXPECT_EQ(f["overall"]["consequential"], json({{"count", 3}, {"detected", 2}, {"rate", 2.0 / 3.0}}));
  EXPECT_EQ(f["overall"]["latent"], json({{"count", 2}, {"detected", 1}, {"rate", 0.5}}));
  EXPECT_EQ(f["overall"]["unmanifested"], json({{"count", 2}, {"detected", 1}, {"rate", 0.5}}));
  const json& c = f["by_class"];
  EXPECT_EQ(c["vision"]["consequential"]["detected"], 1);  // of D1 D2
  EXPECT_EQ(c["vision"]["consequential"]["count"], 2);
  EXPECT_EQ(c["vision"]["unmanifested"], json({{"count", 1}, {"detected", 0}, {"rate", 0.0}}));
  EXPECT_EQ(c["gripper"]["consequential"], json({{"count", 1}, {"detected", 1}, {"rate", 1.0}}));
  EXPECT_EQ(c["gripper"]["latent"], json({{"count", 1}, {"detected", 1}, {"rate", 1.0}}));
  EXPECT_EQ(c["localization"]["latent"], json({{"count", 1}, {"detected", 0}, {"rate", 0.0}}));
  EXPECT_EQ(c["localization"]["consequential"], json({{"count", 0}, {"detected", 0}, {"rate", nullptr}}));
  EXPECT_EQ(c["external"]["unmanifested"]["detected"], 1);
}

TEST_F(ReportTest, FalseAlarmsCountOnlyEpisodesWithoutAnyInjectedFault) {
  WriteReport(dir_, TenEpisodes());
  const json m = ReadJson(Path("metrics.json"));
  // D8 D9 D10 have no fault at all; D9 raised a failure: 1/3. Wilson at 1 of 3, by hand
  // (z^2 = 3.8415): centre (1/3 + z^2/6) / (1 + z^2/3) = 0.42691, half-width
  // z / (1 + z^2/3) sqrt(2/27 + z^2/36) = 0.36542 -> [0.0615, 0.7923] (4 decimals).
  const json& fa = m["diagnosis"]["false_alarms"];
  EXPECT_EQ(fa["fault_free_episodes"], 3);
  EXPECT_EQ(fa["detected"], 1);
  EXPECT_NEAR(fa["rate"].get<double>(), 1.0 / 3.0, kTol);
  EXPECT_EQ(fa["before_fault_start"], 0);  // D6 was detected after its fault started
  EXPECT_EQ(fa["interval_95"]["method"], "wilson");
  EXPECT_NEAR(fa["interval_95"]["lower"].get<double>(), 0.0615, 5e-5);
  EXPECT_NEAR(fa["interval_95"]["upper"].get<double>(), 0.7923, 5e-5);
  // The older key keeps its meaning: episodes without a manifested fault (D6-D10), of
  // which D6 and D9 raised a failure.
  EXPECT_NEAR(m["isolators"]["exact"]["false_alarm_rate"].get<double>(), 0.4, kTol);
}

TEST_F(ReportTest, TimeToDetectPerClassMatchesHandCount) {
  WriteReport(dir_, TenEpisodes());
  const json f = ReadJson(Path("metrics.json"))["diagnosis"]["faults"];
  // Detected manifested faults: D1 vision 2 s, D3 gripper 4 s, D4 gripper 9 s (D6 is
  // unmanifested). All: mean 5, median 4, p90 at 1.8: 4 + 0.8 * 5 = 8. Gripper: 4 and 9,
  // mean and median 6.5, p90 at 0.9: 4 + 0.9 * 5 = 8.5.
  const json& all = f["overall"]["time_to_detection_s"];
  EXPECT_EQ(all["count"], 3);
  EXPECT_NEAR(all["mean"].get<double>(), 5.0, kTol);
  EXPECT_NEAR(all["median"].get<double>(), 4.0, kTol);
  EXPECT_NEAR(all["p90"].get<double>(), 8.0, kTol);
  EXPECT_EQ(f["by_class"]["vision"]["time_to_detection_s"],
            json({{"count", 1}, {"mean", 2.0}, {"median", 2.0}, {"p90", 2.0}}));
  const json& g = f["by_class"]["gripper"]["time_to_detection_s"];
  EXPECT_NEAR(g["mean"].get<double>(), 6.5, kTol);
  EXPECT_NEAR(g["median"].get<double>(), 6.5, kTol);
  EXPECT_NEAR(g["p90"].get<double>(), 8.5, kTol);
  EXPECT_EQ(f["by_class"]["external"]["time_to_detection_s"],
            json({{"count", 0}, {"mean", nullptr}, {"median", nullptr}, {"p90", nullptr}}));
  // The records hold no isolation time.
  EXPECT_TRUE(ReadJson(Path("metrics.json"))["diagnosis"]["time_to_isolation_s"].is_null());
}

TEST_F(ReportTest, IsolationGivenDetectionAndEndToEndMatchHandCount) {
  WriteReport(dir_, TenEpisodes());
  const json i = ReadJson(Path("metrics.json"))["diagnosis"]["isolators"];
  // Single manifested faults D1-D5; detected D1 D3 D4; exact right on D1 D4.
  EXPECT_EQ(i["exact"]["isolation"]["overall"],
            json({{"episodes", 5}, {"detected", 3}, {"correct", 2}, {"accuracy_given_detection", 2.0 / 3.0},
                  {"end_to_end_accuracy", 0.4}}));
  // relation_only: D1 scores multiple, so only D4.
  EXPECT_EQ(i["relation_only"]["isolation"]["overall"]["correct"], 1);
  EXPECT_NEAR(i["relation_only"]["isolation"]["overall"]["accuracy_given_detection"].get<double>(), 1.0 / 3.0, kTol);
  const json& by = i["exact"]["isolation"]["by_class"];
  // vision D1 D2: detected D1, right -> 1/1, 1/2. gripper D3 D4: both detected, D4 right
  // -> 1/2, 1/2. localization D5: undetected -> undefined, 0/1. external: none.
  EXPECT_EQ(by["vision"], json({{"episodes", 2}, {"detected", 1}, {"correct", 1}, {"accuracy_given_detection", 1.0},
                                {"end_to_end_accuracy", 0.5}}));
  EXPECT_EQ(by["gripper"]["accuracy_given_detection"], 0.5);
  EXPECT_TRUE(by["localization"]["accuracy_given_detection"].is_null());
  EXPECT_EQ(by["localization"]["end_to_end_accuracy"], 0.0);
  EXPECT_EQ(by["external"]["episodes"], 0);
}

// The diagnostic look: D1 and D3 had one. Before it, D1 was wrong (gripper) and D3 right;
// after it, D1 right and D3 wrong (the records' own candidates). D4 had none: not counted.
TEST_F(ReportTest, DiagnosticLookIsScoredAtDetectionAndAfter) {
  std::vector<json> records = TenEpisodes();
  json at_detection_d1 = json::object(), at_detection_d3 = json::object();
  for (const std::string& name : kReportIsolators) {
    at_detection_d1[name] = Candidates(0.2, 0.7, 0.1, 0.0);
    at_detection_d3[name] = Candidates(0.1, 0.8, 0.1, 0.0);
  }
  records[0]["isolation"]["at_detection"] = at_detection_d1;
  records[2]["isolation"]["at_detection"] = at_detection_d3;
  WriteReport(dir_, records);
  const json i = ReadJson(Path("metrics.json"))["diagnosis"]["isolators"];
  EXPECT_EQ(i["exact"]["diagnostic_look"],
            json({{"episodes", 2}, {"correct_at_detection", 1}, {"correct_after_look", 1}}));
  EXPECT_EQ(i["flat"]["diagnostic_look"]["episodes"], 2);
  EXPECT_THAT(ReadText(Path("report.md")), HasSubstr("| `exact` | 0.500 (1/2) | 0.500 (1/2) |"));
  WriteReport(dir_, TenEpisodes());
  EXPECT_EQ(ReadJson(Path("metrics.json"))["diagnosis"]["isolators"]["exact"]["diagnostic_look"]["episodes"], 0);
  EXPECT_THAT(ReadText(Path("report.md")), Not(HasSubstr("diagnostic look")));
}

TEST_F(ReportTest, AmbiguityGroupCountsModelsAtOrAboveTheThreshold) {
  WriteReport(dir_, TenEpisodes());
  const json i = ReadJson(Path("metrics.json"))["diagnosis"]["isolators"];
  // Detected episodes D1 D3 D4 D6 D9. exact: one model passes in each but D9 (V and G at
  // .55): sizes 1 1 1 1 2, mean 6/5. relation_only: D1's thirds pass nowhere: 0 1 1 1 2.
  EXPECT_EQ(i["exact"]["ambiguity_group"], json({{"episodes", 5}, {"mean", 1.2}, {"sizes", {{"1", 4}, {"2", 1}}}}));
  EXPECT_EQ(i["relation_only"]["ambiguity_group"],
            json({{"episodes", 5}, {"mean", 1.0}, {"sizes", {{"0", 1}, {"1", 3}, {"2", 1}}}}));
}

TEST_F(ReportTest, WallTimePerEpisodeMatchesHandCount) {
  WriteReport(dir_, TenEpisodes());
  // Wall times 1..10 s: mean and median 5.5, p90 at 8.1: 9 + 0.1 = 9.1.
  const json w = ReadJson(Path("metrics.json"))["diagnosis"]["wall_time_s"];
  EXPECT_EQ(w["count"], 10);
  EXPECT_NEAR(w["mean"].get<double>(), 5.5, kTol);
  EXPECT_NEAR(w["median"].get<double>(), 5.5, kTol);
  EXPECT_NEAR(w["p90"].get<double>(), 9.1, kTol);
}

TEST_F(ReportTest, ADetectionBeforeTheFaultStartedDoesNotDetectIt) {
  // The monitor raised a failure at 4 s; the gripper fault started at 5 s. The episode
  // counts as detected for the older rate, not for the fault (a false alarm, DX-style).
  WriteReport(dir_,
              {DxRecord(1, {Fault("gripper", "robot", true, 1, 5.0)}, true, Candidates(0.1, 0.9, 0.0, 0.0), 4.0)});
  const json m = ReadJson(Path("metrics.json"));
  EXPECT_NEAR(m["isolators"]["exact"]["detection_rate"].get<double>(), 1.0, kTol);
  EXPECT_EQ(m["diagnosis"]["faults"]["overall"]["consequential"]["detected"], 0);
  EXPECT_EQ(m["diagnosis"]["isolators"]["exact"]["isolation"]["overall"]["correct"], 0);
  EXPECT_EQ(m["diagnosis"]["faults"]["overall"]["time_to_detection_s"]["count"], 0);
  // Counted as a false alarm apart: the episode is not fault-free.
  EXPECT_EQ(m["diagnosis"]["false_alarms"]["before_fault_start"], 1);
  EXPECT_EQ(m["diagnosis"]["false_alarms"]["fault_free_episodes"], 0);
  EXPECT_NE(ReadText(Path("report.md")).find("A further 1 episode(s) with injected faults raised their failure before"),
            std::string::npos);
}

TEST_F(ReportTest, TimeToDetectIsMeasuredFromEachFaultsOwnStart) {
  // Vision from 1 s and gripper from 3 s, detected at 5 s: 4 s and 2 s. The record's
  // latency (from the earliest fault) is 4 s for both.
  json r = DxRecord(1, {Fault("vision", "red_box", true, 1, 1.0), Fault("gripper", "robot", true, 1, 3.0)}, true,
                    Candidates(0.6, 0.6, 0.0, 0.0), 5.0);
  r["latency"]["onset_to_detection_s"] = 4.0;
  WriteReport(dir_, {r});
  const json f = ReadJson(Path("metrics.json"))["diagnosis"]["faults"];
  EXPECT_EQ(f["by_class"]["vision"]["time_to_detection_s"]["mean"], 4.0);
  EXPECT_EQ(f["by_class"]["gripper"]["time_to_detection_s"]["mean"], 2.0);
  EXPECT_EQ(f["by_class"]["gripper"]["time_to_isolation_s"]["mean"], 2.0) << "no look: isolated at the detection";
  EXPECT_EQ(f["overall"]["consequential"]["detected"], 2);
  // Two manifested faults: not a single-fault episode, so no isolation counts.
  EXPECT_EQ(ReadJson(Path("metrics.json"))["diagnosis"]["isolators"]["exact"]["isolation"]["overall"]["episodes"], 0);
}

// With a diagnostic look the isolators' final answer comes at the look's last tick (the
// step after the plan's actions in the record's features): 7 s here, detection at 5 s.
TEST_F(ReportTest, TimeToIsolateEndsAtTheDiagnosticLook) {
  json r = DxRecord(1, {Fault("vision", "red_box", true, 1, 1.0)}, true, Candidates(0.6, 0.2, 0.0, 0.0), 5.0);
  r["features"] = json::array({{{"action_index", 1}, {"times", {4.9, 5.0}}, {"models", {{"Vision(red_box)", "11"}}}},
                               {{"action_index", 2}, {"times", {5.5, 6.0, 7.0}}, {"models", {{"Vision(red_box)", "111"}}}}});
  WriteReport(dir_, {r});
  const json v = ReadJson(Path("metrics.json"))["diagnosis"]["faults"]["by_class"]["vision"];
  EXPECT_EQ(v["time_to_detection_s"]["mean"], 4.0);
  EXPECT_EQ(v["time_to_isolation_s"]["mean"], 6.0);
}

TEST_F(ReportTest, ReportMarkdownHasTheDiagnosisSection) {
  WriteReport(dir_, TenEpisodes());
  const std::string md = ReadText(Path("report.md"));
  EXPECT_NE(md.find("## Diagnosis (as the DX competitions score it)"), std::string::npos) << md;
  // Without a diagnostic look the isolators answer at the detection: the same times.
  EXPECT_NE(md.find("| **all** | 0.667 (2/3) | 0.500 (1/2) | 0.500 (1/2) | 5.00 / 4.00 / 8.00 (3) | "
                    "5.00 / 4.00 / 8.00 (3) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| localization | n/a | 0.000 (0/1) | n/a | - | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("0.333 (1/3), 95% interval [0.061, 0.792] (Wilson score interval)"), std::string::npos) << md;
  EXPECT_NE(md.find("| `exact` | 0.667 (2/3) | 0.400 (2/5) | 1.20 (n=5) | 1: 4, 2: 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `relation_only` | 0.333 (1/3) | 0.200 (1/5) | 1.00 (n=5) | 0: 1, 1: 3, 2: 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Time to isolate: the same to the isolators' final answer"), std::string::npos) << md;
  EXPECT_NE(md.find("mean 5.50 s, median 5.50 s, p90 9.10 s (10 episodes)"), std::string::npos) << md;
}

TEST_F(ReportTest, ConsequencesOfOldSchemaRecordsAreDerived) {
  // A schema-3 record has no consequence keys: the reader derives them from the actions,
  // so old campaigns score the same way.
  json r = DxRecord(1, {Fault("vision", "red_box", true, 1, 1.0)}, true, Candidates(0.7, 0.2, 0.1, 0.0), 3.0);
  r["schema"] = 3;
  r["isolation"].erase("at_detection");
  r["faults"][0].erase("consequence");
  r["faults"][0].erase("consequence_action");
  r["faults"][0].erase("manifested_s");  // schema 8's
  r["detection"].erase("check");  // nor a detection check (read as "effect")
  for (const auto& name : kReportIsolators) {
    for (json& c : r["isolation"][name]) c.erase("calibrated");  // schema 12's
  }
  WriteReport(dir_, {r});
  EXPECT_EQ(ReadJson(Path("metrics.json"))["diagnosis"]["faults"]["overall"]["consequential"]["detected"], 1);
}


// Two or more manifested faults, threshold 0.5, detection at 3 s (faults start at 0.5 s):
//   M1 V+G, lists V .6 G .5 L .1       -> group {V, G}: every class and instance named
//      (relation_only: thirds over V G L, nobody passes -> group {}, nothing named)
//   M2 V+G, lists V .7 G .2 L .1       -> group {V}: one of two
//   M3 G+L, lists V .6 G .2 L .1 X .1  -> group {V}: neither
//   M4 V+G, no detection               -> counted, not detected
//   M5 Vision(red_box)+Vision(blue_box), lists V(red_box) .8 -> the class named, one of
//      the two instances
//   M6 one fault                       -> not counted
//   M7 V+G starting at 5 s, detected at 3 s: a false alarm, not a detection of them
std::vector<json> MultiFaultEpisodes() {
  const double third = 1.0 / 3.0;
  return {Record(1, {Fault("vision", "red_box", true), Fault("gripper", "robot", true)}, Candidates(0.6, 0.5, 0.1, 0.0),
                 1.0, {{"relation_only", Candidates(third, third, third, 0.0)}}),
          Record(2, {Fault("vision", "red_box", true), Fault("gripper", "robot", true)}, Candidates(0.7, 0.2, 0.1, 0.0)),
          Record(3, {Fault("gripper", "robot", true), Fault("localization", "robot", true)},
                 Candidates(0.6, 0.2, 0.1, 0.1)),
          Record(4, {Fault("vision", "red_box", true), Fault("gripper", "robot", true)}, nullptr),
          Record(5, {Fault("vision", "red_box", true), Fault("vision", "blue_box", true)},
                 Candidates(0.8, 0.1, 0.1, 0.0)),
          Record(6, {Fault("vision", "red_box", true)}, Candidates(0.8, 0.1, 0.1, 0.0)),
          Record(7, {Fault("vision", "red_box", true, nullptr, 5.0), Fault("gripper", "robot", true, nullptr, 5.0)},
                 Candidates(0.6, 0.5, 0.1, 0.0))};
}

TEST_F(ReportTest, MultiFaultNamingMatchesHandCount) {
  WriteReport(dir_, MultiFaultEpisodes());
  const json m = ReadJson(Path("metrics.json"))["multi_fault"];
  EXPECT_EQ(m["episodes"], 6);  // M1-M5, M7
  EXPECT_EQ(m["detected"], 4);  // M1 M2 M3 M5
  const json& exact = m["isolators"]["exact"]["overall"];
  EXPECT_EQ(exact["all_classes_named"]["count"], 2);   // M1 M5
  EXPECT_EQ(exact["any_class_named"]["count"], 3);     // M1 M2 M5
  EXPECT_EQ(exact["all_instances_named"]["count"], 1);  // M1
  EXPECT_EQ(exact["any_instance_named"]["count"], 3);   // M1 M2 M5
  EXPECT_NEAR(exact["all_classes_named"]["rate"].get<double>(), 0.5, kTol);
  const internal::Interval w = internal::WilsonInterval(2, 4);
  EXPECT_NEAR(exact["all_classes_named"]["interval_95"]["lower"].get<double>(), w.lower, kTol);
  // Groups 2 1 1 1: mean 5/4.
  EXPECT_EQ(m["isolators"]["exact"]["ambiguity_group"],
            json({{"episodes", 4}, {"mean", 1.25}, {"sizes", {{"1", 3}, {"2", 1}}}}));
  const json& pairs = m["isolators"]["exact"]["by_classes"];
  EXPECT_EQ(pairs["gripper+vision"]["episodes"], 4);  // M1 M2 M4 M7
  EXPECT_EQ(pairs["gripper+vision"]["detected"], 2);
  EXPECT_EQ(pairs["gripper+vision"]["all_classes_named"]["count"], 1);
  EXPECT_EQ(pairs["gripper+localization"]["any_class_named"]["count"], 0);
  EXPECT_EQ(pairs["vision"]["all_classes_named"]["count"], 1);
  // relation_only names nothing in M1: M5 only, and M2 M5 for at least one; groups 0 1 1 1.
  const json& relation = m["isolators"]["relation_only"];
  EXPECT_EQ(relation["overall"]["all_classes_named"]["count"], 1);
  EXPECT_EQ(relation["overall"]["any_class_named"]["count"], 2);
  EXPECT_NEAR(relation["ambiguity_group"]["mean"].get<double>(), 0.75, kTol);
}

// Causes: the manifested faults begun at or before the detection (3 s). M1 M2 M3 M5 have two
// each; M8 (V at 0.5 s, G at 4 s, in the look; group {V}) has one, so it is not scored for
// causes, though the plain count calls it a miss: G started later.
TEST_F(ReportTest, MultiFaultCausesAreTheFaultsBegunByTheDetection) {
  std::vector<json> episodes = MultiFaultEpisodes();
  episodes.push_back(Record(8, {Fault("vision", "red_box", true), Fault("gripper", "robot", true, nullptr, 4.0)},
                            Candidates(0.7, 0.2, 0.1, 0.0)));
  WriteReport(dir_, episodes);
  const json exact = ReadJson(Path("metrics.json"))["multi_fault"]["isolators"]["exact"]["overall"];
  EXPECT_EQ(exact["detected"], 5);  // M1 M2 M3 M5 M8
  EXPECT_EQ(exact["all_classes_named"]["count"], 2);  // M1 M5
  EXPECT_EQ(exact["started_later"], 1);               // M8
  EXPECT_EQ(exact["with_causes"], 4);                 // M1 M2 M3 M5
  EXPECT_EQ(exact["all_cause_classes_named"]["count"], 2);    // M1 M5
  EXPECT_EQ(exact["all_cause_instances_named"]["count"], 1);  // M1
  EXPECT_NEAR(exact["all_cause_classes_named"]["rate"].get<double>(), 0.5, kTol);
  const std::string md = ReadText(Path("report.md"));
  EXPECT_THAT(md, HasSubstr("In 1 of the 5 detected episodes a manifested fault began after the detection"));
  EXPECT_THAT(md, HasSubstr("| `exact` | 0.500 (2/4) [0.150, 0.850] | 0.250 (1/4) [0.046, 0.699] |"));
}

TEST_F(ReportTest, MultiFaultSectionOnlyWithSuchEpisodes) {
  WriteReport(dir_, MultiFaultEpisodes());
  const std::string md = ReadText(Path("report.md"));
  EXPECT_THAT(md, HasSubstr("## Two or more manifested faults"));
  EXPECT_THAT(md, HasSubstr("6 scored episodes had two or more manifested faults"));
  EXPECT_THAT(md, HasSubstr("| `exact` | 0.500 (2/4) [0.150, 0.850] | 0.750 (3/4) | 0.250 (1/4) [0.046, 0.699] | "
                            "0.750 (3/4) | 1.25 |"));
  WriteReport(dir_, SixEpisodes());
  EXPECT_THAT(ReadText(Path("report.md")), Not(HasSubstr("## Two or more manifested faults")));
  EXPECT_EQ(ReadJson(Path("metrics.json"))["multi_fault"]["episodes"], 0);
}

TEST_F(ReportTest, MultiFaultSectionScoresTheForestWhenRecordsHoldIt) {
  std::vector<json> episodes = MultiFaultEpisodes();
  // M1's forest names both of its causes.
  episodes[0] = Record(1, {Fault("vision", "red_box", true), Fault("gripper", "robot", true)},
                       Candidates(0.6, 0.5, 0.1, 0.0), 1.0,
                       {{"relation_only", Candidates(1.0 / 3, 1.0 / 3, 1.0 / 3, 0.0)},
                        {"forest", Candidates(0.7, 0.6, 0.0, 0.0)}});
  WriteReport(dir_, episodes);
  const json m = ReadJson(Path("metrics.json"))["multi_fault"]["isolators"];
  ASSERT_TRUE(m.contains("forest")) << m.dump(2);
  EXPECT_EQ(m["forest"]["overall"]["all_classes_named"]["count"], 1);  // M1; the others hold no forest list
  EXPECT_THAT(ReadText(Path("report.md")), HasSubstr("| `forest` |"));
}

TEST(ReportCompare, NewcombeDifferenceMatchesPublishedIntervals) {
  // Newcombe (1998), Stat. Med. 17:873, Table II, method 10 (hybrid score, no continuity
  // correction), printed to 4 decimals: hence half a unit in the 4th.
  const struct {
    int xa, na, xb, nb;
    double lower, upper;
  } cases[] = {{56, 70, 48, 80, 0.0524, 0.3339}, {9, 10, 3, 10, 0.1705, 0.8090}, {6, 7, 2, 7, 0.0582, 0.8062},
               {5, 56, 0, 29, -0.0381, 0.1926}, {0, 10, 0, 20, -0.1611, 0.2775}, {10, 10, 0, 20, 0.6791, 1.0}};
  for (const auto& c : cases) {
    const internal::ProportionGap g = internal::CompareProportions(c.xa, c.na, c.xb, c.nb);
    EXPECT_NEAR(g.difference_95.lower, c.lower, 5e-5) << c.xa << "/" << c.na << " - " << c.xb << "/" << c.nb;
    EXPECT_NEAR(g.difference_95.upper, c.upper, 5e-5) << c.xa << "/" << c.na << " - " << c.xb << "/" << c.nb;
  }
  EXPECT_FALSE(internal::CompareProportions(56, 70, 48, 80).within_noise);  // [0.05, 0.33] excludes 0
  EXPECT_TRUE(internal::CompareProportions(5, 56, 0, 29).within_noise);     // [-0.04, 0.19] holds it
}

TEST(ReportCompare, NoTrialsIsUndefinedNotNoise) {
  const internal::ProportionGap g = internal::CompareProportions(3, 4, 0, 0);
  EXPECT_TRUE(std::isnan(g.difference));
  EXPECT_TRUE(std::isnan(g.difference_95.lower));
  EXPECT_FALSE(g.within_noise);
  EXPECT_NEAR(g.rate_a, 0.75, kTol);
}

class CompareTest : public ReportTest {
 protected:
  void SetUp() override {
    ReportTest::SetUp();
    run_ = Path("run");
    other_ = Path("other");
    fs::create_directories(run_);
    fs::create_directories(other_);
    WriteRun(run_, SixEpisodes());
  }
  static void WriteRun(const std::string& dir, const std::vector<json>& records) {
    std::vector<std::string> lines;
    for (const json& r : records) lines.push_back(r.dump());
    WriteLines((fs::path(dir) / "episodes.jsonl").string(), lines);
  }
  // Twenty single vision faults, all detected and right; no fault-free episode.
  static std::vector<json> TwentyRight() {
    std::vector<json> records;
    for (int k = 0; k < 20; ++k) {
      records.push_back(Record(k, {Fault("vision", "red_box", true)}, Candidates(0.9, 0.05, 0.05, 0.0)));
    }
    return records;
  }
  // Calls ReportDirectory(run_, other) and returns the InputError's message ("" if none).
  std::string CompareError(const std::string& other) {
    try {
      ReportDirectory(run_, other);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string run_, other_;
};

TEST_F(CompareTest, GapsMatchHandCount) {
  WriteRun(other_, TwentyRight());
  const ReportSummary s = ReportDirectory(run_, other_);
  const json c = ReadJson((fs::path(run_) / "metrics.json").string())["comparison"];
  EXPECT_EQ(c["other"], other_);
  EXPECT_EQ(c["other_scored"], 20);
  // SixEpisodes: manifested faults E1 E2 E3 E6, detected E1 E2 E3; the other run 20 of 20.
  EXPECT_EQ(c["detection"]["this"]["successes"], 3);
  EXPECT_EQ(c["detection"]["this"]["trials"], 4);
  EXPECT_EQ(c["detection"]["other"]["trials"], 20);
  EXPECT_NEAR(c["detection"]["difference"].get<double>(), -0.25, kTol);
  // False alarms: E5 of E4 E5 here; the other run has no fault-free episode: undefined.
  EXPECT_EQ(c["false_alarms"]["this"]["successes"], 1);
  EXPECT_TRUE(c["false_alarms"]["difference"].is_null());
  EXPECT_TRUE(c["false_alarms"]["within_noise"].is_null());
  // exact: right on E1 E2 of detected E1 E2 E3 and of single faults E1 E2 E3 E6.
  const json& e2e = c["isolators"]["exact"]["end_to_end"];
  EXPECT_EQ(e2e["this"]["successes"], 2);
  EXPECT_EQ(e2e["this"]["trials"], 4);
  EXPECT_EQ(c["isolators"]["exact"]["given_detection"]["this"]["trials"], 3);
  const internal::ProportionGap want = internal::CompareProportions(2, 4, 20, 20);
  EXPECT_NEAR(e2e["difference_95"]["lower"].get<double>(), want.difference_95.lower, kTol);
  EXPECT_NEAR(e2e["difference_95"]["upper"].get<double>(), want.difference_95.upper, kTol);
  // 0.5 - 1 with Wilson [0.150, 0.850] and [0.839, 1]: upper -0.5 + hypot(0.350, 0.161)
  // = -0.115 < 0, beyond noise. Detection 0.75 - 1: upper -0.25 + hypot(0.204, 0.161)
  // = +0.010, within noise.
  EXPECT_FALSE(e2e["within_noise"].get<bool>());
  EXPECT_TRUE(c["detection"]["within_noise"].get<bool>());
  EXPECT_EQ(s.compared_with, other_);
  EXPECT_EQ(s.compared_figures, 9);  // detection + 4 isolators x 2; false alarms undefined
  const std::string md = ReadText((fs::path(run_) / "report.md").string());
  EXPECT_THAT(md, HasSubstr("## Comparison with `other`"));
  EXPECT_THAT(md, HasSubstr("| class isolation end to end | `exact` | 0.500 (2/4) [0.150, 0.850] | 1.000 (20/20) "
                            "[0.839, 1.000] | -0.500 ["));
  EXPECT_THAT(md, HasSubstr("defined gaps are beyond sampling noise"));
  // OTHER is only read.
  EXPECT_FALSE(fs::exists(fs::path(other_) / "report.md"));
}

TEST_F(CompareTest, EqualRunsHaveNoGap) {
  WriteRun(other_, SixEpisodes());
  const ReportSummary s = ReportDirectory(run_, other_);
  EXPECT_EQ(s.gaps_beyond_noise, 0);
  const json c = ReadJson((fs::path(run_) / "metrics.json").string())["comparison"];
  EXPECT_EQ(c["isolators"]["paper"]["given_detection"]["difference"], 0.0);
  EXPECT_TRUE(c["isolators"]["paper"]["given_detection"]["within_noise"].get<bool>());
  EXPECT_THAT(ReadText((fs::path(run_) / "report.md").string()), HasSubstr("defined gaps are within sampling noise"));
}

TEST_F(CompareTest, TheSameEpisodesUnderOtherParametersArePaired) {
  // The same six episodes with other isolation (a reisolation): exact now names the gripper
  // in E3 (right there) and the gripper in E1 (wrong there); paper as before.
  std::vector<json> other = SixEpisodes();
  other[0] = Record(1, {Fault("vision", "red_box", true)}, Candidates(0.7, 0.2, 0.1, 0.0), 2.0,
                    {{"exact", Candidates(0.2, 0.7, 0.1, 0.0)}});
  other[2] = Record(3, {Fault("gripper", "robot", true)}, Candidates(0.8, 0.1, 0.1, 0.0), 9.0,
                    {{"exact", Candidates(0.1, 0.8, 0.1, 0.0)}});
  WriteRun(other_, other);
  ReportDirectory(run_, other_);
  const json p = ReadJson((fs::path(run_) / "metrics.json").string())["comparison"]["paired"];
  // exact: E1 right here only, E3 right there only; E2 right in both, E6 undetected in both.
  EXPECT_EQ(p["exact"]["only_this"], 1);
  EXPECT_EQ(p["exact"]["only_other"], 1);
  EXPECT_DOUBLE_EQ(p["exact"]["p"].get<double>(), 1.0);
  EXPECT_EQ(p["paper"]["only_this"], 0);
  EXPECT_EQ(p["paper"]["only_other"], 0);
  EXPECT_THAT(ReadText((fs::path(run_) / "report.md").string()), HasSubstr("| `exact` | 1 | 1 | 1 |"));
  // Other isolator inputs (a build that senses otherwise) on the same episodes: still paired.
  other[1]["features"] = json::array({{{"action_index", 0}, {"times", {0.1}}, {"models", {{"Gripper(Robot)", "4"}}}}});
  WriteRun(other_, other);
  ReportDirectory(run_, other_);
  EXPECT_FALSE(ReadJson((fs::path(run_) / "metrics.json").string())["comparison"]["paired"].is_null());
  // Other episodes (another campaign) are not paired.
  WriteRun(other_, TwentyRight());
  ReportDirectory(run_, other_);
  EXPECT_TRUE(ReadJson((fs::path(run_) / "metrics.json").string())["comparison"]["paired"].is_null());
  EXPECT_THAT(ReadText((fs::path(run_) / "report.md").string()), Not(HasSubstr("episode by episode")));
}

// Two runs of different episodes: exact against each other isolator with both runs'
// discordant episodes added up.
TEST_F(CompareTest, OtherEpisodesArePooledForExactAgainstTheOthers) {
  std::vector<json> here = SixEpisodes();
  // E1 (vision): flat names the gripper. exact vs flat here: b 1 (E1), c 0 (E3 both wrong).
  here[0] = Record(1, {Fault("vision", "red_box", true)}, Candidates(0.7, 0.2, 0.1, 0.0), 2.0,
                   {{"flat", Candidates(0.1, 0.8, 0.1, 0.0)}});
  WriteRun(run_, here);
  // There: 20 vision faults; flat wrong on 3, exact wrong (flat right) on 1: b 3, c 1.
  std::vector<json> there = TwentyRight();
  for (int k : {2, 5, 7}) {
    there[static_cast<std::size_t>(k)] = Record(k, {Fault("vision", "red_box", true)}, Candidates(0.9, 0.05, 0.05, 0.0),
                                                nullptr, {{"flat", Candidates(0.05, 0.9, 0.05, 0.0)}});
  }
  there[11] = Record(11, {Fault("vision", "red_box", true)}, Candidates(0.9, 0.05, 0.05, 0.0), nullptr,
                     {{"exact", Candidates(0.05, 0.05, 0.9, 0.0)}});
  WriteRun(other_, there);
  ReportDirectory(run_, other_);
  const json c = ReadJson((fs::path(run_) / "metrics.json").string())["comparison"];
  EXPECT_TRUE(c["paired"].is_null());
  const json& flat = c["pooled"]["flat"];
  EXPECT_EQ(flat["only_exact"], 4);
  EXPECT_EQ(flat["only_other"], 1);
  // 2 P[Binomial(5, 1/2) <= 1] = 2 (1 + 5) / 32.
  EXPECT_NEAR(flat["p"].get<double>(), 0.375, 1e-12);
  // paper had exact's list everywhere but E11 there (exact alone wrong): b 0, c 1.
  EXPECT_EQ(c["pooled"]["paper"]["only_exact"], 0);
  EXPECT_EQ(c["pooled"]["paper"]["only_other"], 1);
  EXPECT_THAT(ReadText((fs::path(run_) / "report.md").string()), HasSubstr("| `flat` | 1 + 3 = 4 | 0 + 1 = 1 | 0.375 |"));
  // The same episodes are paired instead, never pooled.
  WriteRun(other_, here);
  ReportDirectory(run_, other_);
  EXPECT_TRUE(ReadJson((fs::path(run_) / "metrics.json").string())["comparison"]["pooled"].is_null());
}

TEST_F(CompareTest, WithoutCompareThereIsNoComparison) {
  ReportDirectory(run_);
  EXPECT_TRUE(ReadJson((fs::path(run_) / "metrics.json").string())["comparison"].is_null());
  EXPECT_THAT(ReadText((fs::path(run_) / "report.md").string()), Not(HasSubstr("## Comparison")));
}

TEST_F(CompareTest, MissingOrUnreadableOtherIsRefusedNamingIt) {
  const std::string missing = Path("nowhere");
  std::string what = CompareError(missing);
  EXPECT_THAT(what, HasSubstr("comparison run: " + missing + ": not a directory"));
  what = CompareError(other_);  // a directory without episodes.jsonl
  EXPECT_THAT(what, HasSubstr("comparison run: " + other_ + ": no episodes.jsonl"));
  WriteLines((fs::path(other_) / "episodes.jsonl").string(), {"{\"status\": "});
  what = CompareError(other_);
  EXPECT_THAT(what, HasSubstr("comparison run: " + (fs::path(other_) / "episodes.jsonl").string() + ":1:"));
  EXPECT_FALSE(fs::exists(fs::path(run_) / "report.md"));  // nothing written
}

TEST_F(CompareTest, TheRunItselfIsRefused) {
  EXPECT_THAT(CompareError(run_ + "/."), HasSubstr("is the run being reported"));
  EXPECT_FALSE(fs::exists(fs::path(run_) / "report.md"));
}

TEST_F(CompareTest, OtherScenariosAreRefused) {
  std::vector<json> records = SixEpisodes();
  records[0]["scenario"] = "blocks-tower";
  WriteRun(other_, records);
  const std::string what = CompareError(other_);
  EXPECT_THAT(what, HasSubstr("its episodes are of scenarios {blocks-tower, pick_red}, this run's"));
  EXPECT_THAT(what, HasSubstr("not a hold-out gap"));
  EXPECT_FALSE(fs::exists(fs::path(run_) / "report.md"));
}

}  // namespace
}  // namespace faultline::scoring
