// Whole episodes and a campaign through the real `faultline` program, in processes of its
// own, as a user runs them: Bullet, OSMesa, PCL, the monitor, the isolators, the records,
// the video writer and a campaign's pool of forked workers. In the `asan` build this is the
// suite's sanitized run of the simulator (any AddressSanitizer, UBSan or LeakSanitizer
// report aborts the program, so its exit status fails the test); in every build, the
// episodes must end as the seeded regression scenarios say they do.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program.h"
#include "test_paths.h"

namespace faultline::cli {
namespace {

namespace fs = std::filesystem;
using faultline::testing::BinaryPath;
using faultline::testing::MakeTempDir;
using faultline::testing::SourcePath;
using ::testing::HasSubstr;

faultline::testing::ProgramResult Faultline(const std::vector<std::string>& args, const std::string& dir,
                                            const std::string& tag) {
  return faultline::testing::WaitProgram(
      faultline::testing::StartProgram(BinaryPath("tools/faultline"), args, dir, tag));
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(ProgramEpisodes, FaultFreeTransportSucceedsWithItsRecordAndTrace) {
  const std::string dir = MakeTempDir("program_transport");
  const auto r = Faultline({"run", SourcePath("scenarios/transport.yaml"), "--seed", "1", "--out", dir + "/record.json",
                            "--trace", dir + "/trace.jsonl"},
                           dir, "run");
  ASSERT_EQ(r.exit_code(), 0) << r.err;
  const nlohmann::json record = ReadJson(dir + "/record.json");
  EXPECT_EQ(record["status"], "succeeded") << record.dump(2);
  EXPECT_TRUE(record["detection"].is_null());
  ASSERT_EQ(record["actions"].size(), 4u);
  for (const nlohmann::json& a : record["actions"]) EXPECT_EQ(a["truth"], "success") << a.dump();
  std::ifstream trace(dir + "/trace.jsonl");
  int lines = 0;
  for (std::string line; std::getline(trace, line);) ++lines;
  EXPECT_GT(lines, 100);  // a header, the plan, every tick (about 240) and the action events
}

// The regression scenario's golden (tests/data/regression/perceived/) says: detected during
// pick-up by the held check, and every isolator's top candidate is Gripper(Robot).
TEST(ProgramEpisodes, GripperFaultIsDetectedAndNamedWithAVideo) {
  const std::string dir = MakeTempDir("program_no_close");
  const auto r = Faultline({"run", SourcePath("scenarios/faults/gripper_no_close_table.yaml"), "--out",
                            dir + "/record.json", "--video", dir + "/episode.mp4"},
                           dir, "run");
  ASSERT_EQ(r.exit_code(), 0) << r.err;
  const nlohmann::json record = ReadJson(dir + "/record.json");
  EXPECT_EQ(record["status"], "failed");
  ASSERT_FALSE(record["detection"].is_null());
  EXPECT_EQ(record["detection"]["action_index"], 1);
  EXPECT_EQ(record["detection"]["check"], "held");
  for (const char* isolator : {"exact", "paper", "flat"}) {
    const nlohmann::json& top = record["isolation"][isolator].at(0);
    EXPECT_EQ(top["type"], "gripper") << isolator << ": " << top.dump();
  }
  EXPECT_GT(fs::file_size(dir + "/episode.mp4"), 10000u);
}

TEST(ProgramEpisodes, TwoWorkersRecordEveryEpisodeOnceAndOneReplaysEqual) {
  const std::string dir = MakeTempDir("program_campaign");
  const std::string out = dir + "/run";
  const auto r = Faultline({"campaign", SourcePath("scenarios/campaigns/smoke.yaml"), "--out", out, "--episodes", "4",
                            "--jobs", "2"},
                           dir, "campaign");
  ASSERT_EQ(r.exit_code(), 0) << r.err;
  std::ifstream results(out + "/episodes.jsonl");
  std::set<int> indices;
  std::set<int> workers;
  for (std::string line; std::getline(results, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    EXPECT_NE(record["status"], "crashed") << line;
    EXPECT_NE(record["status"], "timeout") << line;
    indices.insert(record["episode"].get<int>());
    workers.insert(record["worker"]["pid"].get<int>());
  }
  EXPECT_EQ(indices, (std::set<int>{0, 1, 2, 3}));
  EXPECT_EQ(workers.size(), 2u);
  EXPECT_TRUE(fs::exists(out + "/report.md"));
  const auto replay = Faultline({"replay", out, "--episode", "1"}, dir, "replay");
  EXPECT_EQ(replay.exit_code(), 0) << replay.err;
  EXPECT_THAT(replay.out + replay.err, HasSubstr("replayed record equals the stored one"));
}

}  // namespace
}  // namespace faultline::cli
