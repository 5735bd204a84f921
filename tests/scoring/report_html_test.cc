// report.html (scoring/report.h) on six recorded episodes of a default campaign, re-isolated
// with the parameters beside them (tests/data/records/def_look2_sample.jsonl and
// .params.yaml): a page whose links all resolve, inside the
// page or to files beside it, with nothing fetched from the network, whose matrix cells list
// the episodes they count; and a report without a manifested fault that names no best
// isolator.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "faultline/isolation/params_yaml.h"
#include "faultline/record/episode_record.h"
#include "faultline/scoring/evidence.h"
#include "faultline/scoring/report.h"
#include "faultline/scoring/scoring.h"
#include "test_paths.h"

namespace faultline::scoring {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every value of attribute `name` ("href", "src", "id") in `html`.
std::vector<std::string> Attributes(const std::string& html, const std::string& name) {
  const std::regex attribute("\\s" + name + "=\"([^\"]*)\"");
  std::vector<std::string> values;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attribute); it != std::sregex_iterator(); ++it) {
    values.push_back((*it)[1].str());
  }
  return values;
}

class ReportHtmlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = faultline::testing::MakeTempDir("report_html");
    records_ = record::ReadRecordsFile(faultline::testing::SourcePath("tests/data/records/def_look2_sample.jsonl"));
    params_ = isolation::LoadParamsFile(faultline::testing::SourcePath("tests/data/records/def_look2_sample.params.yaml"));
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string dir_;
  std::vector<record::EpisodeRecord> records_;
  isolation::IsolatorParams params_;
};

TEST_F(ReportHtmlTest, EveryLinkResolvesAndNothingComesFromTheNetwork) {
  const ReportSummary summary = WriteReport(dir_, records_, {}, nullptr, &params_);
  const fs::path page = fs::path(dir_) / "report.html";
  ASSERT_TRUE(fs::exists(page));
  EXPECT_EQ(summary.files.back(), (fs::path(dir_) / "report.md").string());  // report.md stays last
  const std::string html = ReadText(page);
  EXPECT_THAT(html, Not(HasSubstr("http://")));
  EXPECT_THAT(html, Not(HasSubstr("https://")));
  EXPECT_THAT(html, Not(HasSubstr("<script")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));  // CSS is inline

  const std::vector<std::string> ids = Attributes(html, "id");
  const std::set<std::string> id_set(ids.begin(), ids.end());
  EXPECT_EQ(id_set.size(), ids.size()) << "an id appears twice";
  int anchors = 0, files = 0;
  std::vector<std::string> links = Attributes(html, "href");
  for (const std::string& src : Attributes(html, "src")) links.push_back(src);
  for (const std::string& link : links) {
    if (!link.empty() && link[0] == '#') {
      ++anchors;
      EXPECT_EQ(id_set.count(link.substr(1)), 1u) << link;
    } else {
      ++files;
      EXPECT_TRUE(fs::is_regular_file(fs::path(dir_) / link)) << link;
    }
  }
  EXPECT_GT(anchors, 0);
  EXPECT_GT(files, 0);
}

// With the parameters, metrics.json and report.md count the evidence each manifested fault's
// model saw (internal::ScoreEvidence over the detected episodes); without them there is none.
TEST_F(ReportHtmlTest, WithTheParametersTheReportCountsTheEvidenceEachFaultsModelSaw) {
  WriteReport(dir_, records_, {}, nullptr, &params_);
  std::set<int> detected;
  for (const internal::ScoredEpisode& e : internal::ParseRecords(records_, {}).scored) {
    if (e.detected) detected.insert(e.episode);
  }
  ASSERT_FALSE(detected.empty());
  const internal::EvidenceScore want = internal::ScoreEvidence(records_, {}, detected, params_);
  ASSERT_FALSE(want.single.empty());
  const nlohmann::json got = nlohmann::json::parse(ReadText(fs::path(dir_) / "metrics.json"))["evidence"];
  for (const auto& [type, c] : want.single) {
    EXPECT_EQ(got["single_fault"][type]["faults"], c.faults) << type;
    EXPECT_EQ(got["single_fault"][type]["by_detection"], c.by_detection) << type;
    EXPECT_EQ(got["single_fault"][type]["by_end"], c.by_end) << type;
  }
  EXPECT_EQ(got["multi_fault"]["episodes"], want.multi_episodes);
  EXPECT_THAT(ReadText(fs::path(dir_) / "report.md"), HasSubstr("## Evidence in the symbols"));
  WriteReport(dir_, records_, {}, nullptr, nullptr);
  EXPECT_TRUE(nlohmann::json::parse(ReadText(fs::path(dir_) / "metrics.json"))["evidence"].is_null());
  EXPECT_THAT(ReadText(fs::path(dir_) / "report.md"), Not(HasSubstr("## Evidence in the symbols")));
}

TEST_F(ReportHtmlTest, EachEpisodeShowsItsTruthDetectionCandidatesAndReplayCommand) {
  WriteReport(dir_, records_, {}, nullptr, &params_);
  const std::string html = ReadText(fs::path(dir_) / "report.html");
  const std::string absolute = fs::weakly_canonical(fs::absolute(dir_)).string();
  for (const record::EpisodeRecord& r : records_) {
    const std::string k = std::to_string(r.episode);
    EXPECT_THAT(html, HasSubstr("id=\"episode-" + k + "\""));
    EXPECT_THAT(html, HasSubstr("seed " + std::to_string(r.seed)));
    EXPECT_THAT(html, HasSubstr("faultline replay " + absolute + " --episode " + k + " --video episode_" + k + ".mp4"));
    if (r.detection) {
      EXPECT_THAT(html, HasSubstr("check <code>" + r.detection->check + "</code>"));
    }
  }
  EXPECT_THAT(html, HasSubstr("localization/bias on robot"));  // episode 1's injected fault
  EXPECT_THAT(html, HasSubstr("Localization(Robot) 1.000"));    // ... and its exact candidate
}

// Episodes 134 (an external knock during pick-up, named gripper) and 191 (a gripper fault,
// named external) are detected and misclassified.
TEST_F(ReportHtmlTest, MisclassifiedEpisodesGetTheirTimelinesAndOthersNone) {
  WriteReport(dir_, records_, {}, nullptr, &params_);
  const std::string html = ReadText(fs::path(dir_) / "report.html");
  for (int k : {134, 191}) {
    const std::string path = "timelines/episode_" + std::to_string(k) + ".png";
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir_) / path)) << path;
    EXPECT_THAT(html, HasSubstr("src=\"" + path + "\""));
  }
  for (int k : {1, 2, 14, 55}) EXPECT_FALSE(fs::exists(fs::path(dir_) / ("timelines/episode_" + std::to_string(k) + ".png")));
}

TEST_F(ReportHtmlTest, WithoutParametersThePageSaysHowToGetTheTimelines) {
  WriteReport(dir_, records_);
  const std::string html = ReadText(fs::path(dir_) / "report.html");
  EXPECT_FALSE(fs::exists(fs::path(dir_) / "timelines"));
  EXPECT_THAT(html, HasSubstr("--params"));
}

// Other parameters than the episodes ran with do not reproduce their isolation: no timeline
// that would contradict the recorded result, and a sentence saying why.
TEST_F(ReportHtmlTest, ParametersThatDoNotReproduceTheRecordDrawNoTimeline) {
  isolation::IsolatorParams other = params_;
  for (isolation::FailureModelParams& model : other.models) model.prior_failure = std::min(0.5, 3.0 * model.prior_failure);
  WriteReport(dir_, records_, {}, nullptr, &other);
  const std::string html = ReadText(fs::path(dir_) / "report.html");
  EXPECT_THAT(html, HasSubstr("do not reproduce"));
  EXPECT_FALSE(fs::exists(fs::path(dir_) / "timelines"));
}

// The class matrix of `exact` counts episode 134 (external event, predicted gripper): its cell lists it.
TEST_F(ReportHtmlTest, AMatrixCellListsTheEpisodesItCounts) {
  WriteReport(dir_, records_);
  const std::string html = ReadText(fs::path(dir_) / "report.html");
  // Rows and columns in kClassLabels order: gripper 2, external 4.
  const std::string cell = "id=\"cell-exact-class-4-2\"";
  ASSERT_THAT(html, HasSubstr(cell));
  const std::string list = html.substr(html.find(cell), html.find("</div>", html.find(cell)) - html.find(cell));
  EXPECT_THAT(list, HasSubstr("href=\"#episode-134\""));
  EXPECT_THAT(html, HasSubstr("href=\"#cell-exact-class-4-2\""));
}

// ff_look2's report.md declared `relation_only` best on 300 fault-free episodes, by macro-F1
// alone. With nothing to isolate, nothing is best.
TEST_F(ReportHtmlTest, AReportWithoutAManifestedFaultNamesNoBestIsolator) {
  std::vector<record::EpisodeRecord> fault_free;
  for (const record::EpisodeRecord& r : records_) {
    bool manifested = false;
    for (const record::FaultTruth& f : r.faults) manifested = manifested || f.manifested;
    if (!manifested) fault_free.push_back(r);
  }
  // And a false alarm: the sample's campaign raised none, so a detected episode stands in with
  // its faults removed (nothing injected, yet the monitor raised a failure).
  const auto detected = std::find_if(records_.begin(), records_.end(), [](const auto& r) { return r.detection.has_value(); });
  ASSERT_NE(detected, records_.end());
  fault_free.push_back(*detected);
  fault_free.back().faults.clear();
  ASSERT_GE(fault_free.size(), 2u);
  ASSERT_TRUE(std::any_of(fault_free.begin(), fault_free.end(), [](const auto& r) { return r.detection.has_value(); }));
  const ReportSummary summary = WriteReport(dir_, fault_free);
  EXPECT_EQ(summary.best_isolator, "");
  const std::string md = ReadText(fs::path(dir_) / "report.md");
  EXPECT_THAT(md, Not(HasSubstr("**Best:")));
  EXPECT_THAT(md, HasSubstr("No best isolator"));
  EXPECT_TRUE(nlohmann::json::parse(ReadText(fs::path(dir_) / "metrics.json"))["best_isolator"].is_null());
  EXPECT_THAT(ReadText(fs::path(dir_) / "report.html"), Not(HasSubstr("Best:")));
}

}  // namespace
}  // namespace faultline::scoring
