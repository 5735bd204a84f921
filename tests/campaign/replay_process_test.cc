// `faultline replay` and the episode video through the real program: a one-episode smoke
// campaign, its episode replayed (its record equal to the stored one, with and without a
// video), a doctored record named by its field with exit 4, the input errors with exit 1,
// the episode without its fault (the counterfactual) and every cause of a two-cause
// episode taken out in turn (`counterfactuals`), and the video decoded: one frame per
// perception tick, the layout's size, and the camera panel showing the frame perception
// consumed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "program.h"
#include "test_paths.h"

namespace faultline::tools {
namespace {

using ::testing::HasSubstr;
using faultline::testing::BinaryPath;
using faultline::testing::MakeTempDir;
using faultline::testing::SourcePath;

constexpr int kExitInputError = 1;   // cli::kExitInputError
constexpr int kExitReplayDiffers = 4;  // cli::kExitReplayDiffers

faultline::testing::ProgramResult Faultline(const std::vector<std::string>& args, const std::string& dir,
                                            const std::string& tag) {
  return faultline::testing::WaitProgram(
      faultline::testing::StartProgram(BinaryPath("tools/faultline"), args, dir, tag));
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void WriteLines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const std::string& l : lines) out << l << "\n";
}

// The campaign, run once per test process: one smoke episode (a few seconds).
class ReplayCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(MakeTempDir("replay"));
    run_ = *dir_ + "/run";
    const auto r = Faultline({"campaign", SourcePath("scenarios/campaigns/smoke.yaml"), "--episodes", "1", "--out", run_},
                             *dir_, "campaign");
    ASSERT_EQ(r.exit_code(), 0) << r.err;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  // A copy of the campaign's folder to doctor.
  static std::string Copy(const std::string& name) {
    const std::string to = *dir_ + "/" + name;
    std::filesystem::copy(run_, to, std::filesystem::copy_options::recursive);
    return to;
  }
  static std::string* dir_;
  static std::string run_;
};
std::string* ReplayCommand::dir_ = nullptr;
std::string ReplayCommand::run_;

TEST_F(ReplayCommand, ReplayedRecordEqualsTheStoredOne) {
  const auto r = Faultline({"replay", run_, "--episode", "0"}, *dir_, "equal");
  EXPECT_EQ(r.exit_code(), 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("replayed record equals the stored one"));
}

TEST_F(ReplayCommand, ADifferentStoredRecordIsNamedByItsFirstFieldWithExitFour) {
  const std::string copy = Copy("doctored");
  std::vector<std::string> lines = Lines(copy + "/episodes.jsonl");
  for (std::string& line : lines) {
    nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("episode") != 0) continue;
    j["sim_time_s"] = j["sim_time_s"].get<double>() + 0.5;
    line = j.dump();
  }
  WriteLines(copy + "/episodes.jsonl", lines);
  const auto r = Faultline({"replay", copy, "--episode", "0"}, *dir_, "doctored");
  EXPECT_EQ(r.exit_code(), kExitReplayDiffers) << r.err;
  EXPECT_THAT(r.out, HasSubstr("differs from the stored one"));
  EXPECT_THAT(r.out, HasSubstr("sim_time_s: stored"));
}

TEST_F(ReplayCommand, InputErrorsNameTheirPlaceWithExitOne) {
  const auto missing = Faultline({"replay", *dir_ + "/nowhere", "--episode", "0"}, *dir_, "missing");
  EXPECT_EQ(missing.exit_code(), kExitInputError);
  EXPECT_THAT(missing.err, HasSubstr("nowhere: no such campaign folder"));

  const auto beyond = Faultline({"replay", run_, "--episode", "1"}, *dir_, "beyond");
  EXPECT_EQ(beyond.exit_code(), kExitInputError);
  EXPECT_THAT(beyond.err, HasSubstr("no episode 1 (the campaign has episodes 0 to 0)"));

  const std::string corrupt = Copy("corrupt");
  std::vector<std::string> lines = Lines(corrupt + "/episodes.jsonl");
  lines.at(0) = lines.at(0).substr(0, lines.at(0).size() / 2);
  WriteLines(corrupt + "/episodes.jsonl", lines);
  const auto bad = Faultline({"replay", corrupt, "--episode", "0"}, *dir_, "corrupt");
  EXPECT_EQ(bad.exit_code(), kExitInputError);
  EXPECT_THAT(bad.err, HasSubstr("episodes.jsonl:1"));

  // Campaign files that no longer resolve to the recorded campaign: the first changed key.
  const std::string changed = Copy("changed");
  std::ifstream in(changed + "/campaign.json");
  nlohmann::json identity = nlohmann::json::parse(in);
  identity["campaign"]["params"]["hash"] = "0000000000000000";
  std::ofstream(changed + "/campaign.json") << identity.dump(2);
  const auto stale = Faultline({"replay", changed, "--episode", "0"}, *dir_, "changed");
  EXPECT_EQ(stale.exit_code(), kExitInputError);
  EXPECT_THAT(stale.err, HasSubstr("is not the recorded one (campaign.params.hash: recorded \"0000000000000000\""));

  const std::string unrecorded = Copy("unrecorded");
  lines = Lines(unrecorded + "/episodes.jsonl");
  lines.erase(std::remove_if(lines.begin(), lines.end(),
                             [](const std::string& l) { return nlohmann::json::parse(l).at("episode") == 0; }),
              lines.end());
  WriteLines(unrecorded + "/episodes.jsonl", lines);
  const auto none = Faultline({"replay", unrecorded, "--episode", "0"}, *dir_, "unrecorded");
  EXPECT_EQ(none.exit_code(), kExitInputError);
  EXPECT_THAT(none.err, HasSubstr("episode 0 has no record"));
}

// The counterfactual: the smoke campaign's episode 0 holds one fault (the campaign draws a
// fault-free episode with weight 1 of 5; the test says so if a change of the campaign makes
// it draw none). Run without it, the episode keeps its seed and scenario, records no fault,
// and senses exactly what it sensed until the fault began: a fault cannot change what came
// before it, so a symbol that differs earlier means the fault's removal perturbed something
// else (a random stream, the jitter). The comparison names the removed fault, and every
// isolator's probability of its model with and without it.
TEST_F(ReplayCommand, WithoutItsFaultTheEpisodeSensesTheSameUntilTheFaultBegan) {
  const nlohmann::json stored = nlohmann::json::parse(Lines(run_ + "/episodes.jsonl").at(0));
  ASSERT_EQ(stored.at("faults").size(), 1u) << "the smoke campaign's episode 0 no longer holds exactly one fault";
  const nlohmann::json& fault = stored.at("faults").at(0);
  ASSERT_TRUE(fault.at("manifested").get<bool>()) << "the test needs a fault that began and changed the episode";
  const double start_s = fault.at("start_s").get<double>();
  const std::string out = *dir_ + "/without.jsonl";
  const auto r = Faultline({"replay", run_, "--episode", "0", "--without-fault", "0", "--out", out}, *dir_, "without");
  ASSERT_EQ(r.exit_code(), 0) << r.out << r.err;
  const std::string type = fault.at("type");
  const std::string target = fault.at("target");
  EXPECT_THAT(r.out, HasSubstr("counterfactual of episode 0"));
  EXPECT_THAT(r.out, HasSubstr("without " + type + "(" + target + ") " + fault.at("mode").get<std::string>()));
  EXPECT_THAT(r.out, HasSubstr("exact "));

  const nlohmann::json without = nlohmann::json::parse(Lines(out).at(0));
  EXPECT_EQ(without.at("seed"), stored.at("seed"));
  EXPECT_EQ(without.at("scenario"), stored.at("scenario"));
  EXPECT_TRUE(without.at("faults").empty());
  int before = 0;
  for (const nlohmann::json& a : stored.at("features")) {
    const nlohmann::json* b = nullptr;
    for (const nlohmann::json& c : without.at("features")) {
      if (c.at("action_index") == a.at("action_index")) b = &c;
    }
    const std::vector<double> times = a.at("times");
    for (std::size_t t = 0; t < times.size() && times[t] < start_s; ++t) {
      ASSERT_NE(b, nullptr) << "action " << a.at("action_index") << " sensed before the fault, not without it";
      for (const auto& [model, symbols] : a.at("models").items()) {
        ASSERT_TRUE(b->at("models").contains(model)) << model;
        EXPECT_EQ(b->at("models").at(model).get<std::string>().at(t), symbols.get<std::string>().at(t))
            << model << " at " << times[t] << " s, before the fault began at " << start_s << " s";
        ++before;
      }
    }
  }
  EXPECT_GT(before, 0) << "no tick before the fault began: nothing compared";
  // The removed fault manifested: without it the episode senses something else.
  EXPECT_NE(without.at("features"), stored.at("features"));

  const auto beyond = Faultline({"replay", run_, "--episode", "0", "--without-fault", "1"}, *dir_, "no-fault");
  EXPECT_EQ(beyond.exit_code(), kExitInputError);
  EXPECT_THAT(beyond.err, HasSubstr("episode 0 has no fault 1 (it has 1 fault, 0 to 0)"));
  const auto twice =
      Faultline({"replay", run_, "--episode", "0", "--without-fault", "0", "--without-fault", "0"}, *dir_, "twice");
  EXPECT_EQ(twice.exit_code(), kExitInputError);
  EXPECT_THAT(twice.err, HasSubstr("a fault to take out is named twice"));
}

// `counterfactuals` on a one-episode campaign whose episode has two causes (a vision degrade
// and a localization bias, both begun in move-to-obj before the pose check raised the
// detection; master seed 1 draws such an episode, asserted below): one row per cause, the
// probability it gives without a cause equals what `replay --without-fault` records for
// the same run, and the localization bias is what raised the pose check, so without it the
// detection changes. A corrupt record is named with exit 1.
TEST(Counterfactuals, EachCauseOfATwoCauseEpisodeIsTakenOutInTurn) {
  const std::string dir = MakeTempDir("counterfactuals");
  const std::string spec = dir + "/two_causes.yaml";
  std::ofstream(spec) << "name: two_causes\nmaster_seed: 1\nepisodes: 1\ntimeout_s: 120\n"
                      << "params: " << SourcePath("scenarios/params/default.yaml") << "\n"
                      << "scenarios:\n  - {path: " << SourcePath("scenarios/transport.yaml") << ", weight: 1}\n"
                      << "randomisation:\n  jitter: {position_m: 0.03, yaw_deg: 10}\n  multiple_probability: 1.0\n"
                      << "  faults:\n    none: {weight: 0}\n"
                      << "    vision: {weight: 1, modes: [degrade],\n"
                      << "             onset: {actions: [move-to-obj], time_s: [0.0, 0.5]},\n"
                      << "             intensity: {degrade: [0.9, 1.0]}, persistent: 1.0}\n"
                      << "    localization: {weight: 1, modes: [bias],\n"
                      << "                   onset: {actions: [move-to-obj], time_s: [0.0, 0.5]},\n"
                      << "                   intensity: {bias: [0.2, 0.3]}, persistent: 1.0, direction_deg: [0, 360],\n"
                      << "                   yaw_deg: [-15, 15]}\n";
  const std::string run = dir + "/run";
  const auto campaign = Faultline({"campaign", spec, "--out", run}, dir, "campaign");
  ASSERT_EQ(campaign.exit_code(), 0) << campaign.err;
  const nlohmann::json stored = nlohmann::json::parse(Lines(run + "/episodes.jsonl").at(0));
  ASSERT_TRUE(stored.at("detection").is_object());
  const double detected_s = stored.at("detection").at("time_s").get<double>();
  int localization = -1;
  for (std::size_t k = 0; k < stored.at("faults").size(); ++k) {
    const nlohmann::json& f = stored.at("faults").at(k);
    ASSERT_TRUE(f.at("manifested").get<bool>() && f.at("start_s").get<double>() <= detected_s)
        << "master seed 1 no longer draws an episode with two causes: " << f.dump();
    if (f.at("type") == "localization") localization = static_cast<int>(k);
  }
  ASSERT_EQ(stored.at("detection").at("check"), "pose");
  ASSERT_GE(localization, 0);

  const std::string md = dir + "/study.md";
  const auto r = Faultline({"counterfactuals", run, "--out", md}, dir, "study");
  ASSERT_EQ(r.exit_code(), 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Episodes with two or more causes: 1;"));
  std::vector<std::string> rows;
  for (const std::string& line : Lines(md)) {
    if (line.rfind("| 0 |", 0) == 0) rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), 2u);
  const std::string& row = rows.at(static_cast<std::size_t>(localization));
  EXPECT_THAT(row, HasSubstr("| 0 | " + std::to_string(localization) + " | Localization(Robot) | bias |"));
  EXPECT_THAT(row, HasSubstr("| changed |"));
  EXPECT_EQ(row.substr(row.rfind("| ", row.size() - 3)), "| changed |") << "the detection column: " << row;

  const std::string without = dir + "/without.jsonl";
  const auto replay = Faultline(
      {"replay", run, "--episode", "0", "--without-fault", std::to_string(localization), "--out", without}, dir,
      "replay");
  ASSERT_EQ(replay.exit_code(), 0) << replay.err;
  const nlohmann::json w = nlohmann::json::parse(Lines(without).at(0));
  std::string probability = "no detection";
  if (w.at("isolation").is_object()) {
    for (const nlohmann::json& c : w.at("isolation").at("exact")) {
      if (c.at("model") != "Localization(Robot)") continue;
      probability = fmt::format("{:.3g}", c.at("probability").get<double>());
    }
  }
  EXPECT_THAT(row, HasSubstr("| " + probability + " |")) << row;

  std::vector<std::string> lines = Lines(run + "/episodes.jsonl");
  lines.at(0) = lines.at(0).substr(0, 40);
  WriteLines(run + "/episodes.jsonl", lines);
  const auto corrupt = Faultline({"counterfactuals", run, "--out", md}, dir, "corrupt");
  EXPECT_EQ(corrupt.exit_code(), kExitInputError);
  EXPECT_THAT(corrupt.err, HasSubstr("episodes.jsonl:1"));
  std::filesystem::remove_all(dir);
}

// The video of a replayed episode: the replay with a video still equals the stored record
// (the observer only reads), one frame per perception tick, the layout's size (camera
// 640x480 beside the 480x360 overview and its 120-row caption, a 200-row strip below), and
// a frame's camera panel is the tick's RGB frame (--frames) under the overlays.
TEST_F(ReplayCommand, VideoHasOneFramePerTickAndShowsTheCameraFrame) {
  const std::string video = *dir_ + "/e0.mp4";
  const std::string frames = *dir_ + "/frames";
  const std::string out = *dir_ + "/replayed.jsonl";
  const auto r = Faultline({"replay", run_, "--episode", "0", "--video", video, "--frames", frames, "--out", out},
                           *dir_, "video");
  ASSERT_EQ(r.exit_code(), 0) << r.out << r.err;
  const int ticks = nlohmann::json::parse(Lines(out).at(0)).at("ticks").get<int>();
  ASSERT_GT(ticks, 10);

  cv::VideoCapture capture(video, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  std::vector<cv::Mat> decoded;
  for (cv::Mat f; capture.read(f);) decoded.push_back(f.clone());
  ASSERT_EQ(static_cast<int>(decoded.size()), ticks);
  EXPECT_EQ(decoded[0].cols, 640 + 480);
  EXPECT_EQ(decoded[0].rows, 480 + 200);

  const int tick = ticks / 2;
  char name[32];
  std::snprintf(name, sizeof name, "/tick_%05d_rgb.png", tick);
  const cv::Mat rgb = cv::imread(frames + name, cv::IMREAD_COLOR);  // BGR, as decoded
  ASSERT_FALSE(rgb.empty()) << frames + name;
  cv::Mat diff;
  cv::absdiff(decoded[static_cast<std::size_t>(tick)](cv::Rect(0, 0, 640, 480)), rgb, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  // The overlays (outlines, markers, labels) cover a few percent of the panel and differ
  // by anything; elsewhere only the codec's loss remains. MPEG-4 Part 2 at OpenCV's default
  // quality with 4:2:0 chroma measured a 90th percentile of 3 grey levels here (so a median
  // at most that); 6 leaves margin for other FFmpeg builds, and a wrong or shifted frame
  // differs by tens.
  std::vector<std::uint8_t> d(diff.begin<std::uint8_t>(), diff.end<std::uint8_t>());
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  EXPECT_LE(d[d.size() / 2], 6);
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() * 9 / 10), d.end());
  std::printf("camera panel against the tick's PNG: 90th percentile %d grey levels\n", d[d.size() * 9 / 10]);
  // And the frame of another tick does not pass for it (the robot moves between them).
  cv::absdiff(decoded[static_cast<std::size_t>(tick)](cv::Rect(0, 0, 640, 480)), decoded.front()(cv::Rect(0, 0, 640, 480)), diff);
  EXPECT_GT(cv::mean(diff)[0], 1.0);
}

}  // namespace
}  // namespace faultline::tools
