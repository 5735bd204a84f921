// `faultline replay` and the episode video through the real program: a one-episode smoke
// campaign, its episode replayed (its record equal to the stored one, with and without a
// video), a doctored record named by its field with exit 4, the input errors with exit 1,
// and the video decoded: one frame per perception tick, the layout's size, and the camera
// panel showing the frame perception consumed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
