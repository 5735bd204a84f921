// The campaign engine as a program: the real `faultline` binary with the real
// EpisodeRunner on the smoke campaign (tests/campaign/CMakeLists.txt builds it
// first). Records must not depend on --jobs or sharding; crashed and hung workers are
// recorded and the rest finish; kill -9 then --resume gives every episode exactly
// once; merge finds missing and duplicated episodes.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program.h"
#include "test_paths.h"

namespace faultline::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using faultline::testing::BinaryPath;
using faultline::testing::MakeTempDir;
using faultline::testing::SourcePath;

constexpr int kEpisodes = 6;  // a handful: each episode of the smoke campaign takes ~1-2 s

using Proc = faultline::testing::Process;
using Result = faultline::testing::ProgramResult;

// Starts `faultline args...` with extra environment entries; stdout and stderr go to
// files in `dir`.
Proc Start(const std::vector<std::string>& args, const std::string& dir, const std::string& tag,
           const std::map<std::string, std::string>& env = {}) {
  return faultline::testing::StartProgram(BinaryPath("tools/faultline"), args, dir, tag, env);
}

Result Wait(const Proc& p) { return faultline::testing::WaitProgram(p); }

Result RunFaultline(const std::vector<std::string>& args, const std::string& dir, const std::string& tag,
           const std::map<std::string, std::string>& env = {}) {
  return Wait(Start(args, dir, tag, env));
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream s(ReadText(path));
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

// Records by episode index, without wall_time_s and worker (the fields that depend on the pool).
std::map<int, nlohmann::json> Records(const std::string& path) {
  std::map<int, nlohmann::json> out;
  for (const std::string& line : Lines(path)) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("wall_time_s");
    j.erase("worker");
    const int k = j.at("episode").get<int>();
    EXPECT_FALSE(out.count(k)) << "episode " << k << " twice in " << path;
    out[k] = j;
  }
  return out;
}

std::vector<std::string> Campaign(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"campaign", SourcePath("scenarios/campaigns/smoke.yaml"), "--out", out, "--episodes",
                                std::to_string(kEpisodes)};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST(CampaignProgram, JobsOneAndJobsTwoGiveIdenticalRecords) {
  const std::string dir = MakeTempDir("campaign-jobs");
  const Result one = RunFaultline(Campaign(dir + "/j1", {"--jobs", "1"}), dir, "j1");
  ASSERT_EQ(one.exit_code(), 0) << one.err;
  const Result two = RunFaultline(Campaign(dir + "/j2", {"--jobs", "2"}), dir, "j2");
  ASSERT_EQ(two.exit_code(), 0) << two.err;
  const auto a = Records(dir + "/j1/episodes.jsonl");
  const auto b = Records(dir + "/j2/episodes.jsonl");
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kEpisodes));
  EXPECT_EQ(a, b);
  // campaign.json: the same campaign (hash) in both, and the report was written.
  const auto c1 = nlohmann::json::parse(ReadText(dir + "/j1/campaign.json"));
  const auto c2 = nlohmann::json::parse(ReadText(dir + "/j2/campaign.json"));
  EXPECT_EQ(c1["hash"], c2["hash"]);
  EXPECT_EQ(c1["campaign"]["episodes"], kEpisodes);
  EXPECT_TRUE(std::filesystem::exists(dir + "/j1/report.md"));
  std::filesystem::remove_all(dir);
}

TEST(CampaignProgram, CrashedAndHungWorkersAreRecordedAndTheRestFinish) {
  const std::string dir = MakeTempDir("campaign-crash");
  // A copy of the smoke campaign with a shorter watchdog (paths made absolute): long enough
  // for a normal episode on a loaded 2-core machine (about 5 s alone, twice that when the
  // suite runs beside it), short enough to end the hung one soon.
  std::string text = ReadText(SourcePath("scenarios/campaigns/smoke.yaml"));
  text.replace(text.find("timeout_s: 120"), 14, "timeout_s: 40");
  for (const std::string rel : {"../params/default.yaml", "../transport.yaml", "../table.yaml"}) {
    text.replace(text.find(rel), rel.size(), SourcePath("scenarios/" + rel.substr(3)));
  }
  std::ofstream(dir + "/short.yaml") << text;
  const Result r = RunFaultline({"campaign", dir + "/short.yaml", "--out", dir + "/out", "--episodes", "5", "--jobs", "2"}, dir,
                       "run", {{"FAULTLINE_TEST_CRASH_EPISODE", "1"}, {"FAULTLINE_TEST_HANG_EPISODE", "3"}});
  ASSERT_EQ(r.exit_code(), 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("test hooks active"));
  const auto recs = Records(dir + "/out/episodes.jsonl");
  ASSERT_EQ(recs.size(), 5u) << r.err;
  EXPECT_EQ(recs.at(1)["status"], "crashed");
  EXPECT_THAT(recs.at(1)["invalid_reason"].get<std::string>(), HasSubstr("SIGSEGV"));
  EXPECT_EQ(recs.at(3)["status"], "timeout");
  EXPECT_THAT(recs.at(3)["invalid_reason"].get<std::string>(), HasSubstr("timeout_s = 40"));
  for (int k : {0, 2, 4}) {
    const std::string s = recs.at(k)["status"];
    EXPECT_TRUE(s == "succeeded" || s == "failed" || s == "invalid") << k << ": " << s;
  }
  // A synthetic record keeps the planned ground truth and the episode's seed.
  EXPECT_TRUE(recs.at(1)["faults"].is_array());
  EXPECT_EQ(recs.at(1)["detection"], nullptr);
  std::filesystem::remove_all(dir);
}

// Live (not zombie) processes whose command line has an argument equal to `arg`.
int LiveProcessesWithArgument(const std::string& arg) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = ReadText(entry.path().string() + "/stat");
    const std::size_t paren = stat.rfind(')');
    if (paren == std::string::npos || paren + 2 >= stat.size() || stat[paren + 2] == 'Z') continue;
    std::istringstream cmdline(ReadText(entry.path().string() + "/cmdline"));
    for (std::string a; std::getline(cmdline, a, '\0');) n += a == arg ? 1 : 0;
  }
  return n;
}

// Waits until `path` holds at least `n` complete lines (bounded).
bool WaitForLines(const std::string& path, std::size_t n, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (Lines(path).size() >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(CampaignProgram, KillNineThenResumeRunsEveryEpisodeExactlyOnce) {
  const std::string dir = MakeTempDir("campaign-kill");
  const std::string out = dir + "/out";
  const std::string results = out + "/episodes.jsonl";
  // Episode 3 hangs (test hook, not set for the resume), so the kill surely comes mid-run.
  const Proc p = Start(Campaign(out, {"--jobs", "2"}), dir, "killed", {{"FAULTLINE_TEST_HANG_EPISODE", "3"}});
  ASSERT_TRUE(WaitForLines(results, 2, 120)) << ReadText(p.err_path);
  EXPECT_EQ(LiveProcessesWithArgument(out), 3);  // the campaign and its two workers
  ::kill(p.pid, SIGKILL);
  const Result killed = Wait(p);
  ASSERT_TRUE(WIFSIGNALED(killed.status));
  // The workers die with their parent (PR_SET_PDEATHSIG): none is left running.
  for (int i = 0; i < 100 && LiveProcessesWithArgument(out) > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(LiveProcessesWithArgument(out), 0) << "orphaned workers of the killed campaign";
  const std::size_t kept = Lines(results).size();
  ASSERT_LT(kept, static_cast<std::size_t>(kEpisodes)) << "the campaign finished before the kill";
  // A kill during a write leaves a truncated last line: simulate one.
  { std::ofstream(results, std::ios::app) << R"({"episode": 5, "status": "succ)"; }

  const Result again = RunFaultline(Campaign(out, {"--jobs", "2"}), dir, "no-resume");
  EXPECT_EQ(again.exit_code(), 1) << again.err;  // results exist: --resume is needed
  EXPECT_THAT(again.err, HasSubstr("--resume"));

  const Result resumed = RunFaultline(Campaign(out, {"--jobs", "2", "--resume"}), dir, "resumed");
  ASSERT_EQ(resumed.exit_code(), 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("dropping a truncated last line"));
  const std::string text = ReadText(results);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto recs = Records(results);  // each line parses; no index twice
  EXPECT_EQ(Lines(results).size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_EQ(recs.size(), static_cast<std::size_t>(kEpisodes));
  // ... and they equal an uninterrupted run.
  const Result ref = RunFaultline(Campaign(dir + "/ref", {"--jobs", "1"}), dir, "ref");
  ASSERT_EQ(ref.exit_code(), 0) << ref.err;
  EXPECT_EQ(recs, Records(dir + "/ref/episodes.jsonl"));
  // Resuming a complete campaign runs nothing and succeeds.
  const Result noop = RunFaultline(Campaign(out, {"--resume"}), dir, "noop");
  EXPECT_EQ(noop.exit_code(), 0) << noop.err;
  EXPECT_THAT(noop.err, HasSubstr("0 to run"));
  std::filesystem::remove_all(dir);
}

TEST(CampaignProgram, SigtermKeepsCompleteLinesAndExitsBySignalAndTheFileIsLocked) {
  const std::string dir = MakeTempDir("campaign-term");
  const std::string results = dir + "/out/episodes.jsonl";
  // Episode 2 hangs (test hook; the watchdog is 120 s), so the campaign is surely still
  // running when the second campaign starts and when SIGTERM comes.
  const Proc p = Start(Campaign(dir + "/out", {"--jobs", "1"}), dir, "term", {{"FAULTLINE_TEST_HANG_EPISODE", "2"}});
  ASSERT_TRUE(WaitForLines(results, 2, 120)) << ReadText(p.err_path);
  // While it runs, a second campaign on the same results file is refused (flock).
  const Result second = RunFaultline(Campaign(dir + "/out", {"--resume"}), dir, "second");
  EXPECT_EQ(second.exit_code(), 1) << second.err;
  EXPECT_THAT(second.err, HasSubstr("another faultline campaign is writing"));
  ::kill(p.pid, SIGTERM);
  const Result r = Wait(p);
  ASSERT_TRUE(WIFSIGNALED(r.status)) << r.err;
  EXPECT_EQ(WTERMSIG(r.status), SIGTERM);
  EXPECT_THAT(r.err, HasSubstr("--resume"));
  const std::string text = ReadText(results);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(Lines(results).size(), 2u);  // 0 and 1; the hung episode 2 left nothing
  const Result resumed = RunFaultline(Campaign(dir + "/out", {"--resume"}), dir, "resumed");
  ASSERT_EQ(resumed.exit_code(), 0) << resumed.err;
  EXPECT_EQ(Records(results).size(), static_cast<std::size_t>(kEpisodes));
  std::filesystem::remove_all(dir);
}

// A disk that fills up during the campaign: a file size limit (prlimit, util-linux) with
// SIGXFSZ ignored fails the append with EFBIG, as a full disk fails it with ENOSPC. The
// campaign stops with an error naming the file, the results file keeps complete records only
// (the failed line is cut back off), and --resume afterwards completes them.
TEST(CampaignProgram, AFullDiskStopsWithAClearErrorKeepsCompleteRecordsAndResumeCompletes) {
  const std::string dir = MakeTempDir("campaign-full");
  const std::string out = dir + "/out";
  const std::string results = out + "/episodes.jsonl";
  // Room for campaign.json and two or three of the six records (each 6-10 kB).
  std::vector<std::string> args = {"-c", "trap '' XFSZ; exec prlimit --fsize=25000:25000 \"$0\" \"$@\"",
                                   BinaryPath("tools/faultline")};
  for (const std::string& a : Campaign(out, {"--jobs", "2"})) args.push_back(a);
  const Result full = Wait(faultline::testing::StartProgram("/bin/sh", args, dir, "full"));
  ASSERT_EQ(full.exit_code(), 1) << full.err;
  EXPECT_THAT(full.err, HasSubstr(results + ": write failed: File too large"));
  const std::string text = ReadText(results);
  ASSERT_FALSE(text.empty()) << full.err;
  EXPECT_EQ(text.back(), '\n');
  const std::vector<std::string> kept = Lines(results);
  ASSERT_GE(kept.size(), 1u);
  ASSERT_LT(kept.size(), static_cast<std::size_t>(kEpisodes));
  EXPECT_EQ(Records(results).size(), kept.size());  // each line a whole record
  const Result resumed = RunFaultline(Campaign(out, {"--jobs", "2", "--resume"}), dir, "resumed");
  ASSERT_EQ(resumed.exit_code(), 0) << resumed.err;
  EXPECT_THAT(resumed.err, Not(HasSubstr("truncated")));
  const std::vector<std::string> all = Lines(results);
  ASSERT_EQ(Records(results).size(), static_cast<std::size_t>(kEpisodes));
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(all[i], kept[i]) << "record " << i << " changed";
  std::filesystem::remove_all(dir);
}

TEST(CampaignProgram, ShardsMergeIntoTheOneProcessRunAndMergeFindsGaps) {
  const std::string dir = MakeTempDir("campaign-merge");
  // Three shards, two into one directory and one into another.
  for (const auto& [shard, out] : std::vector<std::pair<std::string, std::string>>{
           {"0/3", dir + "/a"}, {"1/3", dir + "/a"}, {"2/3", dir + "/b"}}) {
    const Result r = RunFaultline(Campaign(out, {"--shard", shard}), dir, "shard" + shard.substr(0, 1));
    ASSERT_EQ(r.exit_code(), 0) << r.err;
  }
  // Shard I holds exactly the indices k % 3 == I.
  for (int i = 0; i < 3; ++i) {
    const std::string f = (i < 2 ? dir + "/a" : dir + "/b") + "/episodes.shard-" + std::to_string(i) + "-of-3.jsonl";
    for (const auto& [k, rec] : Records(f)) EXPECT_EQ(k % 3, i) << f;
  }
  const Result merged = RunFaultline({"merge", dir + "/a", dir + "/b", "--out", dir + "/m"}, dir, "merge");
  ASSERT_EQ(merged.exit_code(), 0) << merged.err;
  const std::vector<std::string> lines = Lines(dir + "/m/episodes.jsonl");
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kEpisodes));
  for (int k = 0; k < kEpisodes; ++k) {
    EXPECT_EQ(nlohmann::json::parse(lines[static_cast<std::size_t>(k)])["episode"], k);  // sorted
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/m/report.md"));
  const Result ref = RunFaultline(Campaign(dir + "/ref"), dir, "ref");
  ASSERT_EQ(ref.exit_code(), 0) << ref.err;
  EXPECT_EQ(Records(dir + "/m/episodes.jsonl"), Records(dir + "/ref/episodes.jsonl"));

  // Missing: shard b left out (episodes 2, 5).
  const Result missing = RunFaultline({"merge", dir + "/a", "--out", dir + "/m2"}, dir, "missing");
  EXPECT_EQ(missing.exit_code(), 1);
  EXPECT_THAT(missing.err, HasSubstr("missing episodes 2, 5 (2 of 6)"));
  // Duplicated: the one-process run merged with the shards.
  const Result dup = RunFaultline({"merge", dir + "/a", dir + "/ref", "--out", dir + "/m3"}, dir, "dup");
  EXPECT_EQ(dup.exit_code(), 1);
  EXPECT_THAT(dup.err, HasSubstr("duplicated episodes 0-1, 3-4"));
  // Another campaign (another episode count, hence another hash) is refused.
  const Result other_run = RunFaultline({"campaign", SourcePath("scenarios/campaigns/smoke.yaml"), "--out", dir + "/other",
                                "--episodes", "2"},
                               dir, "other");
  ASSERT_EQ(other_run.exit_code(), 0) << other_run.err;
  const Result other = RunFaultline({"merge", dir + "/a", dir + "/other", "--out", dir + "/m4"}, dir, "mix");
  EXPECT_EQ(other.exit_code(), 1);
  EXPECT_THAT(other.err, HasSubstr("different campaigns"));
  // A campaign into a directory of another campaign is refused too.
  const Result clash = RunFaultline(Campaign(dir + "/other"), dir, "clash");
  EXPECT_EQ(clash.exit_code(), 1);
  EXPECT_THAT(clash.err, HasSubstr("written by another campaign"));
  std::filesystem::remove_all(dir);
}

TEST(CampaignProgram, BadArgumentsAreUsageErrors) {
  const std::string dir = MakeTempDir("campaign-args");
  for (const std::string shard : {"3/3", "1/0", "x", "-1/2"}) {
    const Result r = RunFaultline(Campaign(dir + "/o", {"--shard", shard}), dir, "shard");
    EXPECT_EQ(r.exit_code(), 2) << shard << ": " << r.err;
  }
  const Result jobs = RunFaultline(Campaign(dir + "/o", {"--jobs", "0"}), dir, "jobs");
  EXPECT_EQ(jobs.exit_code(), 2) << jobs.err;
  const Result hook = RunFaultline(Campaign(dir + "/o"), dir, "hook", {{"FAULTLINE_TEST_CRASH_EPISODE", "one"}});
  EXPECT_EQ(hook.exit_code(), 1) << hook.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace faultline::tools
