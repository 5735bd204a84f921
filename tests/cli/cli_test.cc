// The `faultline` program's commands, run in-process through RunMain: outputs,
// golden isolation results on the bundled example traces, and the error contract
// (one line naming file/line/key; exit 1 for bad files, 2 for bad arguments).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "golden.h"
#include "test_paths.h"

namespace faultline::cli {
namespace {

using ::testing::HasSubstr;
using faultline::testing::MakeTempDir;
using faultline::testing::SourcePath;

struct RunResult {
  int code = 0;
  std::string out;
  std::string err;
};

RunResult RunCli(std::vector<std::string> args) {
  args.insert(args.begin(), "faultline");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  RunResult r;
  r.code = RunMain(static_cast<int>(argv.size()), argv.data());
  std::fflush(stdout);
  r.out = ::testing::internal::GetCapturedStdout();
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(HmmCommand, MatchesHandComputedTwoStateExample) {
  const RunResult r = RunCli({"hmm", SourcePath("tests/data/hmm/two_state.json")});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Forward by hand: alpha1 = (0.30, 0.04); alpha2 = (0.30*0.7+0.04*0.4)*0.4 = 0.0904,
  // (0.30*0.3+0.04*0.6)*0.3 = 0.0342; alpha3 = (0.0904*0.7+0.0342*0.4)*0.1 = 0.0076960,
  // (0.0904*0.3+0.0342*0.6)*0.6 = 0.0285840; P(y) = 0.03628.
  // Tolerance: a handful of double operations, ~1e-15 relative; 1e-12 is generous.
  EXPECT_NEAR(j.at("log_likelihood").get<double>(), std::log(0.03628), 1e-12);
  // Viterbi by hand: v1 = (0.30, 0.04); v2 = (max(0.21, 0.016)*0.4, max(0.09, 0.024)*0.3)
  // = (0.084, 0.027), both from state 0; v3 = (max(0.0588, 0.0108)*0.1,
  // max(0.0252, 0.0162)*0.6) = (0.00588, 0.01512): path 0, 0, 1 with P = 0.01512.
  EXPECT_EQ(j.at("viterbi_path"), nlohmann::json({0, 0, 1}));
  EXPECT_NEAR(j.at("viterbi_log_probability").get<double>(), std::log(0.01512), 1e-12);
  const auto& post = j.at("posteriors");
  ASSERT_EQ(post.size(), 3u);
  // Last row is the filtered distribution: (0.007696, 0.028584) / 0.03628.
  EXPECT_NEAR(post[2][0].get<double>(), 0.007696 / 0.03628, 1e-12);
  EXPECT_NEAR(post[2][1].get<double>(), 0.028584 / 0.03628, 1e-12);
}

struct BadHmmCase {
  const char* name;
  const char* json;
  const char* message;
};

class HmmCommandRejects : public ::testing::TestWithParam<BadHmmCase> {};

TEST_P(HmmCommandRejects, BadFileWithExitOneAndNamedPlace) {
  const std::string dir = MakeTempDir("hmm");
  const std::string path = WriteFile(dir, "bad.json", GetParam().json);
  const RunResult r = RunCli({"hmm", path});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_THAT(r.err, HasSubstr(path));
  EXPECT_THAT(r.err, HasSubstr(GetParam().message));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HmmCommandRejects,
    ::testing::Values(
        BadHmmCase{"RowSum", R"({"start":[1],"transition":[[0.9]],"emission":[[1]],"observations":[0]})",
                   "transition[0] sums to 0.9"},
        BadHmmCase{"UnknownKey", R"({"start":[1],"transition":[[1]],"emission":[[1]],"observations":[0],"extra":1})",
                   "unknown key 'extra'"},
        BadHmmCase{"MissingKey", R"({"start":[1],"transition":[[1]],"emission":[[1]]})",
                   "missing required key 'observations'"},
        BadHmmCase{"Ragged", R"({"start":[0.5,0.5],"transition":[[0.5,0.5],[1]],"emission":[[1],[1]],"observations":[0]})",
                   "transition[1]: has 1 entries"},
        BadHmmCase{"SymbolRange", R"({"start":[1],"transition":[[1]],"emission":[[1]],"observations":[0,3]})",
                   "observations[1] = 3"},
        BadHmmCase{"NotANumber", R"({"start":["a"],"transition":[[1]],"emission":[[1]],"observations":[0]})",
                   "start[0]: expected a number"},
        BadHmmCase{"Negative", R"({"start":[1.5,-0.5],"transition":[[1,0],[0,1]],"emission":[[1],[1]],"observations":[0]})",
                   "start[0] = 1.5 is not a probability"},
        BadHmmCase{"Impossible", R"({"start":[1,0],"transition":[[1,0],[0,1]],"emission":[[1,0],[0,1]],"observations":[1]})",
                   "probability 0"},
        BadHmmCase{"Syntax", R"({"start":[1,)", "invalid JSON"},
        BadHmmCase{"DuplicateKey", R"({"start":[1],"transition":[[1]],"emission":[[1]],"observations":[0],"start":[0]})",
                   "start: duplicate key 'start'"},
        BadHmmCase{"NumberBeyondDouble", R"({"start":[1e400],"transition":[[1]],"emission":[[1]],"observations":[0]})",
                   "start: number out of range"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Cli, BadArgumentsExitTwoWithOneLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, {"nonsense"}, {"hmm"}, {"hmm", "/no/such/file.json"},
        {"isolate", SourcePath("scenarios/traces/transport_vision.jsonl")},
        {"isolate", "--params", SourcePath("scenarios/params/handset.yaml"), "--bogus", "x"}}) {
    const RunResult r = RunCli(args);
    EXPECT_EQ(r.code, kExitUsage) << ::testing::PrintToString(args);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Cli, UnknownCommandIsNamed) {
  const RunResult r = RunCli({"nonsense", "x"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_THAT(r.err, HasSubstr("unknown command 'nonsense'"));
  EXPECT_THAT(r.err, HasSubstr("isolate"));
  EXPECT_THAT(RunCli({"--frobnicate"}).err, HasSubstr("unknown option '--frobnicate'"));
}

TEST(Cli, HelpExitsZeroOnEveryCommand) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"hmm", "--help"}, {"isolate", "--help"}, {"report", "--help"},
        {"calibrate", "--help"}, {"merge", "--help"}}) {
    const RunResult r = RunCli(args);
    EXPECT_EQ(r.code, kExitOk);
    EXPECT_THAT(r.out, HasSubstr("Usage"));
  }
}

// The scoring commands need no simulator: they exist in every build and fail on bad input
// with exit 1 and the file named.
TEST(Cli, ReportAndCalibrateNameTheMissingInput) {
  const std::string dir = faultline::testing::MakeTempDir("cli-report");
  RunResult r = RunCli({"report", dir});
  EXPECT_EQ(r.code, kExitInputError) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no episodes.jsonl"));
  r = RunCli({"calibrate", dir, "--out", dir + "/p.yaml"});
  EXPECT_EQ(r.code, kExitInputError) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no episodes*.jsonl in this folder"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/p.yaml"));
}

// Golden isolation results of the bundled example traces. Regenerate with
// FAULTLINE_UPDATE_GOLDEN=1 and give the reason in the commit message.
class IsolateGolden : public ::testing::TestWithParam<std::string> {};

nlohmann::json Summary(const nlohmann::json& out) {
  nlohmann::json s;
  s["failure_detected"] = out.at("failure_detected");
  if (!out.at("failure_detected").get<bool>()) return s;
  s["detection"] = out.at("detection");
  for (const char* mode : {"paper", "exact"}) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& m : out.at("isolation").at(mode).at("models")) {
      nlohmann::json entry{{"model", m.at("model")}, {"probability", m.at("probability")},
                           {"isolated", m.at("isolated")}};
      if (m.contains("onset_action")) entry["onset_action"] = m.at("onset_action");
      list.push_back(entry);
    }
    s[mode] = list;
  }
  return s;
}

TEST_P(IsolateGolden, MatchesGoldenFile) {
  const std::string trace = SourcePath("scenarios/traces/" + GetParam() + ".jsonl");
  const RunResult r = RunCli({"isolate", "--json", "--params", SourcePath("scenarios/params/handset.yaml"), trace});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json got = Summary(nlohmann::json::parse(r.out));
  const nlohmann::json want = faultline::testing::GoldenFor(got, "tests/data/traces/" + GetParam() + ".golden.json");
  ASSERT_FALSE(want.is_null());
  ASSERT_EQ(got.at("failure_detected"), want.at("failure_detected"));
  if (!want.at("failure_detected").get<bool>()) return;
  EXPECT_EQ(got.at("detection"), want.at("detection"));
  for (const char* mode : {"paper", "exact"}) {
    ASSERT_EQ(got.at(mode).size(), want.at(mode).size()) << mode;
    for (std::size_t i = 0; i < want.at(mode).size(); ++i) {
      const auto& g = got.at(mode)[i];
      const auto& w = want.at(mode)[i];
      EXPECT_EQ(g.at("model"), w.at("model")) << mode << " rank " << i;
      EXPECT_EQ(g.at("isolated"), w.at("isolated")) << mode << " " << w.at("model");
      EXPECT_EQ(g.value("onset_action", -1), w.value("onset_action", -1)) << mode << " " << w.at("model");
      // Golden probabilities are printed with 17 significant digits by nlohmann;
      // 1e-9 absorbs compiler/libm differences, far below any behavioural change.
      EXPECT_NEAR(g.at("probability").get<double>(), w.at("probability").get<double>(), 1e-9)
          << mode << " " << w.at("model");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Traces, IsolateGolden,
                         ::testing::Values("transport_nominal", "transport_vision",
                                           "transport_gripper_drop", "transport_external_move",
                                           "transport_localization", "transport_two_faults"));

// The example traces carry the injected truth; in exact mode the top candidate
// must be it (and both for the two-fault trace).
TEST(IsolateExamples, ExactModeNamesTheInjectedCauses) {
  const struct {
    const char* trace;
    std::vector<std::string> expected;
  } cases[] = {
      {"transport_vision", {"Vision(red_box)"}},
      {"transport_gripper_drop", {"Gripper(Robot)"}},
      {"transport_external_move", {"ExternalEvent"}},
      {"transport_localization", {"Localization(Robot)"}},
      {"transport_two_faults", {"Gripper(Robot)", "ExternalEvent"}},
  };
  for (const auto& c : cases) {
    const RunResult r = RunCli({"isolate", "--json", "--params", SourcePath("scenarios/params/handset.yaml"),
                             SourcePath(std::string("scenarios/traces/") + c.trace + ".jsonl")});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::vector<std::string> got;
    for (const auto& m : j.at("isolation").at("exact").at("candidates")) got.push_back(m.at("model"));
    EXPECT_EQ(got, c.expected) << c.trace;
  }
}

TEST(IsolateCommand, TextOutputShowsTraceCandidatesAndTruth) {
  const RunResult r = RunCli({"isolate", "--params", SourcePath("scenarios/params/handset.yaml"),
                           SourcePath("scenarios/traces/transport_vision.jsonl")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("failure detected: action 1"));
  EXPECT_THAT(r.out, HasSubstr("1. Vision(red_box)"));
  EXPECT_THAT(r.out, HasSubstr("injected (recorded ground truth"));
}

struct BadTraceCase {
  const char* name;
  const char* lines;
  const char* message;
};

class IsolateRejects : public ::testing::TestWithParam<BadTraceCase> {};

TEST_P(IsolateRejects, BadTraceWithFileLineAndKey) {
  const std::string dir = MakeTempDir("trace");
  const std::string path = WriteFile(dir, "bad.jsonl", GetParam().lines);
  const RunResult r = RunCli({"isolate", "--params", SourcePath("scenarios/params/handset.yaml"), path});
  EXPECT_EQ(r.code, kExitInputError) << r.err;
  EXPECT_THAT(r.err, HasSubstr(GetParam().message));
  std::filesystem::remove_all(dir);
}


INSTANTIATE_TEST_SUITE_P(
    Cases, IsolateRejects,
    ::testing::Values(
        BadTraceCase{"NoHeader", R"({"event":"plan"})", "bad.jsonl:1: event: the first line must be"},
        BadTraceCase{"UnknownEvent", "{\"event\":\"episode\",\"objects\":[\"a\"]}\n{\"event\":\"jump\"}",
                     "bad.jsonl:2: event: unknown event 'jump'"},
        BadTraceCase{"UnknownObject",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[{"name":"b","p":[0,0,0]}],"holding":null},"observe":{"objects":[]}})",
                     "bad.jsonl:2: expect.objects[0].name: unknown object 'b'"},
        BadTraceCase{"UnknownShapedLike",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[],"holding":null},"observe":{"objects":[],"segments":[{"p":[0,0,0],"shaped_like":["a","c"]}]}})",
                     "bad.jsonl:2: observe.segments[0].shaped_like: unknown object 'c'"},
        BadTraceCase{"UnknownColouredLike",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[],"holding":null},"observe":{"objects":[],"segments":[{"p":[0,0,0],"coloured_like":["c"]}]}})",
                     "bad.jsonl:2: observe.segments[0].coloured_like: unknown object 'c'"},
        BadTraceCase{"PresentedNotHeld",
                     "{\"event\":\"episode\",\"objects\":[\"a\",\"b\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[],"holding":"a","presented":"b"},"observe":{"objects":[]}})",
                     "bad.jsonl:2: expect.presented: must be the object expected in the hand ('holding')"},
        BadTraceCase{"DroppedAndPresented",
                     "{\"event\":\"episode\",\"objects\":[\"a\",\"b\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[],"holding":"a","presented":"a","dropped":"b"},"observe":{"objects":[]}})",
                     "bad.jsonl:2: expect.dropped: a look presents the object in the hand ('presented') or looks for a dropped one, not both"},
        BadTraceCase{"Typo",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[],"holding":null},"observe":{"objects":[{"name":"a","p":[0,0,0],"scroe":1}]}})",
                     "bad.jsonl:2: observe.objects[0].scroe: unknown key 'scroe'"},
        BadTraceCase{"ShortPoint",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"tick","time_s":0,"expect":{"objects":[{"name":"a","p":[0,0]}]},"observe":{"objects":[]}})",
                     "expected 3 numbers, got 2"},
        BadTraceCase{"UnknownAction",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"action_start","index":0,"action":"fly","args":["a"],"time_s":0})",
                     "bad.jsonl:2: action 'fly' is not in the relation table"},
        BadTraceCase{"EndWithoutStart",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"action_end","index":0,"status":"failure","time_s":0})",
                     "bad.jsonl:2: action_end for action 0 that is not running"},
        BadTraceCase{"PlanInsideAction",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"action_start","index":0,"action":"move-to-obj","args":["a"],"time_s":0})"
                     "\n{\"event\":\"plan\"}",
                     "bad.jsonl:3: a plan starts while action 0 is running"},
        BadTraceCase{"DuplicateKey", "{\"event\":\"episode\",\"objects\":[\"a\"],\"objects\":[\"b\"]}",
                     "bad.jsonl:1: objects: duplicate key 'objects'"},
        BadTraceCase{"NumberBeyondDouble",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"tick","time_s":1e400,"expect":{"objects":[]},"observe":{"objects":[]}})",
                     "bad.jsonl:2: time_s: number out of range"},
        BadTraceCase{"BadStatus",
                     "{\"event\":\"episode\",\"objects\":[\"a\"]}\n"
                     R"({"event":"action_end","index":0,"status":"meh","time_s":0})",
                     "bad.jsonl:2: status: expected success or failure"},
        BadTraceCase{"BrokenJson", "{\"event\":\"episode\",\"objects\":[\"a\"]}\n{\"event\":",
                     "bad.jsonl:2: invalid JSON"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace faultline::cli
