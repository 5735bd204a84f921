// The corpus of malformed inputs (tests/data/malformed/) through the real `faultline`
// program: each must end with exit 1 (a bad file) or 2 (a bad argument), never 0 or 3,
// with one line on stderr naming the file and its line or key, nothing on stdout, and
// nothing written: every case runs against a fresh directory whose contents must be the
// same afterwards. One line on stderr also shows that no episode ran (an episode logs its
// renderer first).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "program.h"
#include "test_paths.h"

namespace faultline::cli {
namespace {

namespace fs = std::filesystem;
using faultline::testing::BinaryPath;
using faultline::testing::MakeTempDir;
using faultline::testing::SourcePath;
using ::testing::HasSubstr;

struct Malformed {
  const char* name;
  /// The command line; {data} is tests/data/malformed, {src}/ the source tree, {tmp} the
  /// case's fresh directory.
  std::vector<std::string> args;
  /// Put into {tmp} first: relative path <- a file of {data} ("": an empty directory).
  std::vector<std::pair<std::string, std::string>> setup;
  int exit_code;
  std::vector<std::string> message;  ///< pieces of the line on stderr (placeholders expanded)
  bool sim = false;                  ///< needs a command of the simulator build
};

void PrintTo(const Malformed& c, std::ostream* os) { *os << c.name; }

std::string Expand(std::string text, const std::string& tmp) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"{data}", SourcePath("tests/data/malformed")}, {"{src}/", SourcePath("")}, {"{tmp}", tmp}}) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size())) {
      text.replace(at, key.size(), value);
    }
  }
  return text;
}

// Every path under `dir` with its contents ("/" for a directory).
std::map<std::string, std::string> Snapshot(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    std::ostringstream text;
    if (entry.is_directory()) {
      text << "/";
    } else {
      text << std::ifstream(entry.path(), std::ios::binary).rdbuf();
    }
    out[fs::relative(entry.path(), dir).string()] = text.str();
  }
  return out;
}

class MalformedInput : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedInput, IsRefusedNamingTheFileAndWritesNothing) {
  const Malformed& c = GetParam();
#ifndef FAULTLINE_WITH_SIM
  if (c.sim) GTEST_SKIP() << "needs the simulator's commands";
#endif
  const std::string tmp = MakeTempDir("malformed");
  const std::string logs = MakeTempDir("malformed-logs");
  for (const auto& [path, source] : c.setup) {
    const fs::path target = fs::path(tmp) / path;
    fs::create_directories(target.parent_path());
    if (source.empty()) {
      fs::create_directory(target);
    } else {
      fs::copy_file(SourcePath("tests/data/malformed/" + source), target);
    }
  }
  const std::map<std::string, std::string> before = Snapshot(tmp);
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(Expand(a, tmp));

  const faultline::testing::ProgramResult r =
      faultline::testing::WaitProgram(faultline::testing::StartProgram(BinaryPath("tools/faultline"), args, logs, "faultline"));
  EXPECT_EQ(r.exit_code(), c.exit_code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line, before any episode: " << r.err;
  for (const std::string& piece : c.message) EXPECT_THAT(r.err, HasSubstr(Expand(piece, tmp)));
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(Snapshot(tmp), before) << "something was written into " << tmp;
  fs::remove_all(tmp);
  fs::remove_all(logs);
}

const std::string kTransport = "{src}/scenarios/transport.yaml";
const std::string kHandset = "{src}/scenarios/params/handset.yaml";

std::vector<std::string> Isolate(const std::string& trace) { return {"isolate", "--params", kHandset, trace}; }
std::vector<std::string> Merge() { return {"merge", "{tmp}/shard", "--out", "{tmp}/merged"}; }

INSTANTIATE_TEST_SUITE_P(
    Corpus, MalformedInput,
    ::testing::Values(
        // Command line: output paths are checked before any work.
        Malformed{"OutputIsADirectory", {"run", kTransport, "--out", "{tmp}/out"}, {{"out", ""}}, 2,
                  {"--out: {tmp}/out: is a directory, not a file"}, true},
        Malformed{"TraceUnderAFile", {"run", kTransport, "--trace", "{tmp}/file/trace.jsonl"},
                  {{"file", "hmm_duplicate_key.json"}}, 2,
                  {"--trace: {tmp}/file/trace.jsonl: {tmp}/file is a file, not a directory"}, true},
        Malformed{"FramesAtAFile", {"run", kTransport, "--frames", "{tmp}/file", "--out", "{tmp}/out.json"},
                  {{"file", "hmm_duplicate_key.json"}}, 2, {"--frames: {tmp}/file: is a file, not a directory"}, true},
        Malformed{"OutputFolderMissing", {"run", kTransport, "--out", "{tmp}/none/out.json"}, {}, 2,
                  {"--out: {tmp}/none/out.json: its folder {tmp}/none does not exist"}, true},
        Malformed{"CalibrateOutputIsADirectory", {"calibrate", "{tmp}/c", "--out", "{tmp}/params"},
                  {{"c/episodes.jsonl", "episodes_duplicated_record.jsonl"}, {"params", ""}}, 2,
                  {"--out: {tmp}/params: is a directory, not a file"}},
        Malformed{"CalibrateRunBinsWithIndependentEmissions",
                  {"calibrate", "{tmp}/c", "--base", kHandset, "--run-bins", "1,4", "--out", "{tmp}/p.yaml"},
                  {{"c/episodes.jsonl", "episodes_duplicated_record.jsonl"}}, 1,
                  {"calibrate: --run-bins needs autoregressive emissions (--emissions autoregressive)"}},
        Malformed{"CalibrateRunBinsNotIncreasing",
                  {"calibrate", "{tmp}/c", "--base", kHandset, "--emissions", "autoregressive", "--run-bins", "1,4,2",
                   "--out", "{tmp}/p.yaml"},
                  {{"c/episodes.jsonl", "episodes_duplicated_record.jsonl"}}, 1,
                  {"calibrate: --run-bins: run_bins: must be strictly increasing"}},
        Malformed{"NegativeSeed", {"run", kTransport, "--seed", "-1", "--out", "{tmp}/out.json"}, {}, 2,
                  {"--seed: expected a decimal integer from 0 to 18446744073709551615, got '-1'"}, true},
        Malformed{"SeedOf23Digits", {"run", kTransport, "--seed", "12345678901234567890123", "--out", "{tmp}/out.json"},
                  {}, 2, {"--seed: ", "got '12345678901234567890123'"}, true},
        Malformed{"UnknownCommand", {"nonsense", "{tmp}"}, {}, 2, {"unknown command 'nonsense'"}},
        // Scenario, parameter and campaign files (strict YAML).
        Malformed{"ScenarioDuplicatePlan", {"run", "{data}/scenario_duplicate_plan.yaml", "--out", "{tmp}/out.json"}, {},
                  1, {"{data}/scenario_duplicate_plan.yaml:8:1: plan: duplicate key 'plan' (first at line 7)"}, true},
        Malformed{"ScenarioKeyIsAList", {"run", "{data}/scenario_key_is_a_list.yaml", "--out", "{tmp}/out.json"}, {}, 1,
                  {"{data}/scenario_key_is_a_list.yaml:4:3: ", "a mapping key must be a name"}, true},
        Malformed{"ScenarioPlanTooLong", {"run", "{data}/scenario_plan_too_long.yaml", "--out", "{tmp}/out.json"}, {}, 1,
                  {"{data}/scenario_plan_too_long.yaml:8:3: plan: 257 actions, more than the limit of 256"}, true},
        Malformed{"ScenarioUrdfIsADirectory",
                  {"run", "{data}/scenario_urdf_is_a_directory.yaml", "--out", "{tmp}/out.json"}, {}, 1,
                  {"{data}/scenario_urdf_is_a_directory.yaml:3:", "robot.urdf: ", "is a directory, not a URDF file"},
                  true},
        Malformed{"ScenarioIsADirectory", {"run", "{tmp}/scenario.yaml", "--out", "{tmp}/out.json"},
                  {{"scenario.yaml", ""}}, 1, {"{tmp}/scenario.yaml: is a directory, not a file"}, true},
        Malformed{"ParamsDuplicateThreshold",
                  {"isolate", "--params", "{data}/params_duplicate_threshold.yaml",
                   "{src}/scenarios/traces/transport_vision.jsonl"},
                  {}, 1, {"params_duplicate_threshold.yaml:4:1: threshold: duplicate key 'threshold' (first at line 3)"}},
        Malformed{"ParamsVersionOne",
                  {"isolate", "--params", "{data}/params_version_1.yaml", "{src}/scenarios/traces/transport_vision.jsonl"},
                  {}, 1,
                  {"params_version_1.yaml:14:1: version: version 1 predates the gripper symbol closed_empty"}},
        Malformed{"CampaignDuplicateEpisodes", {"campaign", "{data}/campaign_duplicate_episodes.yaml", "--out", "{tmp}/out"},
                  {}, 1,
                  {"{data}/campaign_duplicate_episodes.yaml:5:1: episodes: duplicate key 'episodes' (first at line 4)"},
                  true},
        // Parameters that cannot isolate a scenario's plan: refused before any episode runs.
        Malformed{"CampaignParamsWithoutARow", {"campaign", "{data}/campaign_params_without_a_row.yaml", "--out", "{tmp}/out"},
                  {}, 1,
                  {"{data}/campaign_params_without_a_row.yaml:9:", "params_without_pick_up_row.yaml do not fit scenario",
                   "scenario 'transport', plan[1]: the parameters' relation table has no 'pick-up' row"},
                  true},
        Malformed{"RunParamsWithoutARow",
                  {"run", kTransport, "--params", "{data}/params_without_pick_up_row.yaml", "--out", "{tmp}/out.json"}, {}, 1,
                  {"{data}/params_without_pick_up_row.yaml: scenario 'transport', plan[1]: the parameters' relation table "
                   "has no 'pick-up' row"},
                  true},
        // Traces (JSONL): parse errors and replay errors name their line.
        Malformed{"TraceDuplicateKey", Isolate("{data}/trace_duplicate_key.jsonl"), {}, 1,
                  {"{data}/trace_duplicate_key.jsonl:1: objects: duplicate key 'objects'"}},
        Malformed{"TraceNumberBeyondDouble", Isolate("{data}/trace_number_beyond_double.jsonl"), {}, 1,
                  {"{data}/trace_number_beyond_double.jsonl:2: time_s: number out of range"}},
        Malformed{"TracePlanInsideAction", Isolate("{data}/trace_plan_inside_action.jsonl"), {}, 1,
                  {"{data}/trace_plan_inside_action.jsonl:3: a plan starts while action 0 is running"}},
        Malformed{"TraceUnknownAction", Isolate("{data}/trace_unknown_action.jsonl"), {}, 1,
                  {"{data}/trace_unknown_action.jsonl:3: ", "'fly-to'"}},
        Malformed{"TracePlanTooLong", Isolate("{data}/trace_plan_too_long.jsonl"), {}, 1,
                  {"{data}/trace_plan_too_long.jsonl:514: event: the plan has more than 256 actions"}},
        // HMM files (JSON).
        Malformed{"HmmDuplicateKey", {"hmm", "{data}/hmm_duplicate_key.json"}, {}, 1,
                  {"{data}/hmm_duplicate_key.json: observations: duplicate key 'observations'"}},
        Malformed{"HmmNumberBeyondDouble", {"hmm", "{data}/hmm_number_beyond_double.json"}, {}, 1,
                  {"{data}/hmm_number_beyond_double.json: emission[0]: number out of range"}},
        // Episode records (episodes.jsonl), read by report.
        Malformed{"EpisodesDuplicateKey", {"report", "{tmp}/c"}, {{"c/episodes.jsonl", "episodes_duplicate_key.jsonl"}},
                  1, {"{tmp}/c/episodes.jsonl:1: episode: duplicate key 'episode'"}},
        Malformed{"EpisodesNumberBeyondDouble", {"report", "{tmp}/c"},
                  {{"c/episodes.jsonl", "episodes_number_beyond_double.jsonl"}}, 1,
                  {"{tmp}/c/episodes.jsonl:1: wall_time_s: number out of range"}},
        Malformed{"EpisodesDuplicatedRecord", {"report", "{tmp}/c"},
                  {{"c/episodes.jsonl", "episodes_duplicated_record.jsonl"}}, 1,
                  {"{tmp}/c/episodes.jsonl:2: episode 0 is recorded twice (first at line 1)"}},
        // Features of an older alphabet: calibration and re-isolation refuse them, report does not need them.
        Malformed{"CalibrateFromSchema8Features", {"calibrate", "{tmp}/c", "--out", "{tmp}/p.yaml"},
                  {{"c/episodes.jsonl", "episodes_schema8_features.jsonl"}}, 1,
                  {"{tmp}/c/episodes.jsonl: episode 1: schema 8 features predate the gripper symbol closed_empty"}},
        Malformed{"ReisolateSchema8Features",
                  {"reisolate", "{tmp}/c", "--params", "{src}/scenarios/params/default.yaml", "--out", "{tmp}/out"},
                  {{"c/episodes.jsonl", "episodes_schema8_features.jsonl"}}, 1,
                  {"{tmp}/c/episodes.jsonl:1: schema 8 features predate the gripper symbol closed_empty"}},
        Malformed{"ReisolateDetectionOfAnUnknownObject",
                  {"reisolate", "{tmp}/c", "--params", "{src}/scenarios/params/default.yaml", "--out", "{tmp}/out"},
                  {{"c/episodes.jsonl", "episodes_detection_object_unknown.jsonl"}}, 1,
                  {"{tmp}/c/episodes.jsonl:1: detection.object 'ghost' is not one of the episode's objects"}},
        Malformed{"EpisodesIsADirectory", {"report", "{tmp}/c"}, {{"c/episodes.jsonl", ""}}, 1,
                  {"{tmp}/c/episodes.jsonl: is a directory, not a file"}},
        // campaign.json, read by merge and resume.
        Malformed{"MergeEpisodeCountHuge", Merge(), {{"shard/campaign.json", "campaign_json_episodes_huge.json"}}, 1,
                  {"{tmp}/shard/campaign.json: campaign.episodes: integer 99999999999 is out of range"}},
        Malformed{"MergeEpisodeCountNegative", Merge(), {{"shard/campaign.json", "campaign_json_episodes_negative.json"}},
                  1, {"{tmp}/shard/campaign.json: campaign.episodes: -3 is outside [1, 10000000]"}},
        Malformed{"MergeEpisodeCountString", Merge(), {{"shard/campaign.json", "campaign_json_episodes_string.json"}}, 1,
                  {"{tmp}/shard/campaign.json: campaign.episodes: expected an integer, got \"many\""}},
        Malformed{"MergeDuplicateKey", Merge(), {{"shard/campaign.json", "campaign_json_duplicate_key.json"}}, 1,
                  {"{tmp}/shard/campaign.json: campaign.episodes: duplicate key 'episodes'"}},
        // A record of another campaign in a results file to resume.
        Malformed{"ResumeForeignRecord",
                  {"campaign", "{src}/scenarios/campaigns/smoke.yaml", "--out", "{tmp}/c", "--resume"},
                  {{"c/episodes.jsonl", "resume_foreign_record.jsonl"}}, 1,
                  {"{tmp}/c/episodes.jsonl:1: episode 0 is not this campaign's: recorded scenario 'table' seed 1"},
                  true}),
    [](const ::testing::TestParamInfo<Malformed>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace faultline::cli
