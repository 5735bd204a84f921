// The episode loop: perception drives the monitor, the isolator sees predicates only.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "faultline/testbed/episode_loop.h"
#include "faultline/isolation/features.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/isolation/trace.h"
#include "faultline/common/data_paths.h"
#include "faultline/common/input_error.h"
#include "faultline/learned/forest.h"
#include "faultline/scoring/reisolation.h"
#include "faultline/testbed/scenario_runs.h"
#include "faultline/testbed/scenario_loader.h"
#include "test_paths.h"
#include "faultline/record/trace_file.h"

namespace faultline::testbed {
namespace {

using faultline::testing::MakeTempDir;
using faultline::testing::SourcePath;

isolation::IsolatorParams DefaultParams() { return isolation::LoadParamsFile(common::DefaultParamsPath()); }

TEST(EpisodeLoop, FaultFreeTransportPassesEveryActionWithoutAlarm) {
  const Scenario scenario = LoadScenario(SourcePath("scenarios/transport.yaml"));
  EpisodeRunner runner(DefaultParams());
  const nlohmann::json r = record::ToJson(runner.Run(scenario, 7, 0));
  EXPECT_EQ(r["status"], "succeeded") << r.dump(2);
  EXPECT_TRUE(r["detection"].is_null());
  for (const auto& a : r["actions"]) {
    EXPECT_EQ(a["status"], "success") << a.dump();
    EXPECT_EQ(a["truth"], "success") << a.dump();
  }
  // 10 Hz over some 17 s of simulated time.
  EXPECT_GT(r["ticks"].get<int>(), 120);
  EXPECT_TRUE(r["faults"].empty());
}

// The issue-3 success rates must hold with the perception-driven monitor: it hides no
// real failure (here seed 8 of blocks_tower really knocks its top block off) and raises at
// most one false alarm in 12 seeds, the campaign goal of <= 5% false alarms (0.6 expected
// in 12 at that rate). Blocks-tower seed 9 has one: a template-match miss on the single
// frame that ends move-to-obj (README, known limitations). The rate over 300 seeds is
// measured by scenarios/campaigns/fault_free.yaml.
class PerceivedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(PerceivedScenario, FaultFreeMonitorAgreesWithTruthOnJitteredSeeds) {
  const Scenario scenario = LoadScenario(SourcePath("scenarios/" + GetParam() + ".yaml"));
  EpisodeRunner runner(DefaultParams());
  int truth_succeeded = 0;
  int false_alarms = 0;
  std::string missed, alarms;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const nlohmann::json r = record::ToJson(runner.Run(scenario, seed, static_cast<int>(seed)));
    bool truth_failed = false;
    for (const auto& a : r["actions"]) truth_failed = truth_failed || a["truth"] == "failure";
    const bool detected = !r["detection"].is_null();
    if (!truth_failed) ++truth_succeeded;
    if (truth_failed && !detected) missed += "\n  seed " + std::to_string(seed);
    if (!truth_failed && detected) {
      ++false_alarms;
      alarms += "\n  seed " + std::to_string(seed) + ": " + r["detection"].dump();
    }
  }
  EXPECT_TRUE(missed.empty()) << "real failures the monitor did not see:" << missed;
  EXPECT_LE(false_alarms, 1) << "false alarms:" << alarms;
  EXPECT_GE(truth_succeeded, 11);
}

// The learned baseline in the loop: with the bundled forest beside the bundled params the
// record holds `forest` lists at detection and after the look, and they equal the ones
// recomputed offline from the record's features (what `faultline reisolate` does).
TEST(EpisodeLoop, ForestInTheLoopEqualsTheForestOnTheRecord) {
  const Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_weak_transport.yaml"));
  std::optional<learned::Forest> forest = learned::LoadForestBeside(common::DefaultParamsPath());
  ASSERT_TRUE(forest.has_value()) << "no " << learned::ForestPathFor(common::DefaultParamsPath());
  const learned::Forest offline = learned::Forest::Load(learned::ForestPathFor(common::DefaultParamsPath()));
  EpisodeRunner runner(DefaultParams(), std::move(forest));
  const record::EpisodeRecord r = runner.Run(scenario, scenario.seed, 0);
  ASSERT_TRUE(r.detection.has_value());
  ASSERT_TRUE(r.isolation->isolators.count(record::kForestIsolator));
  record::EpisodeRecord again = r;
  learned::AddForestIsolation(offline, &again);
  EXPECT_EQ(again.isolation, r.isolation);
  // Read back through JSON, the lists survive.
  EXPECT_EQ(record::FromJson(record::ToJson(r), "loop").isolation, r.isolation);
  // Without a forest, no lists.
  EpisodeRunner plain(DefaultParams());
  EXPECT_FALSE(plain.Run(scenario, scenario.seed, 0).isolation->isolators.count(record::kForestIsolator));
}

// Isolation never steers the robot, so re-isolating a record from its features under the
// parameters it ran with reproduces its isolation exactly (`faultline reisolate`): at
// detection (the detection's check included) and after the diagnostic look, one fault of
// each class.
TEST(EpisodeLoop, ReisolationFromTheRecordEqualsTheLoop) {
  const isolation::IsolatorParams params = DefaultParams();
  EpisodeRunner runner(params);
  for (const char* name : {"gripper_weak_transport", "vision_misidentify_tower", "localization_bias_table",
                           "external_remove_table"}) {
    const Scenario scenario = LoadScenario(SourcePath(std::string("scenarios/faults/") + name + ".yaml"));
    const record::EpisodeRecord r = runner.Run(scenario, scenario.seed, 0);
    ASSERT_TRUE(r.detection.has_value()) << name;
    ASSERT_FALSE(r.isolation->at_detection.empty()) << name << ": no diagnostic look";
    EXPECT_EQ(scoring::Reisolate(r, params, name), r.isolation) << name;
  }
}

// A degrade fault on red_box (object 0), begun in pick-up(red_box) as the hand closes over it.
sim::FaultSpec DegradeAtTheGrasp() {
  sim::FaultSpec degrade;
  degrade.type = sim::FaultType::kVision;
  degrade.mode = "degrade";
  degrade.target = 0;
  degrade.onset = {1, 1.0};
  return degrade;
}

// Vision(red_box)'s symbols in the diagnostic look of an episode of `s`, whose detection must be
// by `check`.
std::string LookVisionSymbols(EpisodeRunner& runner, const Scenario& s, const std::string& check) {
  const record::EpisodeRecord r = runner.Run(s, s.seed, 0);
  EXPECT_TRUE(r.detection && r.detection->check == check) << (r.detection ? r.detection->reason : "no detection");
  EXPECT_EQ(r.features.back().action_index, static_cast<int>(s.plan.size())) << "no look";
  return r.features.back().models.at("Vision(red_box)");
}

// The look presents what the hand holds (sim::ManipulationParams::present_x_m): a grip
// too weak for the grasp's force (a "grip" detection while carrying, the box still between
// the pads) makes the look show red_box to the camera. Once the hand is there (before, the
// box is out of view or behind the arm: unobserved), Vision(red_box) reads detected on
// every tick of the look's dwell with a healthy camera, and unrecognised on every one once a
// degrade fault, begun while the hand hid the box at the grasp, has painted it grey.
TEST(EpisodeLoop, TheLookShowsTheHeldObjectToTheCamera) {
  Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_weak_transport.yaml"));
  scenario.faults[0].intensity = 0.1;  // 1.5 N per pad: below the grip band, enough to hold 100 g
  EpisodeRunner runner(DefaultParams());
  // The symbols from the first one seen on: all `symbol`, and at least the dwell's 10 ticks.
  const auto seen_as = [](const std::string& symbols, int symbol) {
    const std::size_t first = symbols.find_first_not_of('0' + isolation::kVisionUnobserved);
    if (first == std::string::npos) return false;
    const std::string seen = symbols.substr(first);
    return seen.size() >= 10 && seen == std::string(seen.size(), static_cast<char>('0' + symbol));
  };
  const std::string healthy = LookVisionSymbols(runner, scenario, "grip");
  EXPECT_TRUE(seen_as(healthy, isolation::kVisionDetected)) << healthy;
  scenario.faults.push_back(DegradeAtTheGrasp());
  const std::string degraded = LookVisionSymbols(runner, scenario, "grip");
  EXPECT_TRUE(seen_as(degraded, isolation::kVisionUnrecognised)) << degraded;
}

// The look finds what the pads lost (Monitor::Look::dropped): the box slips out while
// carried (a 2% grip, the bundled scenario), and the look stands back from where it lands, so
// the camera sees the floor there. Vision(red_box) reads detected on at least the dwell's
// ticks with a healthy camera, and unrecognised on as many once a degrade fault, begun while
// the hand hid the box at the grasp, has painted it grey; no tick reads the other.
TEST(EpisodeLoop, TheLookFindsTheDroppedObjectOnTheFloor) {
  Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_weak_transport.yaml"));
  EpisodeRunner runner(DefaultParams());
  const auto count = [](const std::string& symbols, int symbol) {
    return std::count(symbols.begin(), symbols.end(), static_cast<char>('0' + symbol));
  };
  const std::string healthy = LookVisionSymbols(runner, scenario, "held");
  EXPECT_GE(count(healthy, isolation::kVisionDetected), 10) << healthy;
  EXPECT_EQ(count(healthy, isolation::kVisionUnrecognised), 0) << healthy;
  scenario.faults.push_back(DegradeAtTheGrasp());
  const std::string degraded = LookVisionSymbols(runner, scenario, "held");
  EXPECT_GE(count(degraded, isolation::kVisionUnrecognised), 10) << degraded;
  EXPECT_EQ(count(degraded, isolation::kVisionDetected), 0) << degraded;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PerceivedScenario, ::testing::Values("transport", "blocks_tower", "table"));

// The held opening in the loop (Expectation::finger_gap_m): a no_close that takes the finger
// motors' force while the open hand approaches the blue block lets the fingers drift off the
// opening the executor holds them at. The Gripper symbol reads off_command from some tick
// after the fault starts until the close is commanded (then something is expected in the
// hand), and on no tick of the fault-free part of the episode.
TEST(EpisodeLoop, FingersDriftingOffTheirHeldOpeningReadOffCommand) {
  const Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_no_close_approach_tower.yaml"));
  EpisodeRunner runner(DefaultParams());
  const record::EpisodeRecord r = runner.Run(scenario, scenario.seed, 0);
  ASSERT_EQ(r.faults.size(), 1u);
  ASSERT_TRUE(r.faults[0].started);
  const double start_s = r.faults[0].start_s;
  const char off_command = static_cast<char>('0' + isolation::kGripperOffCommand);
  int before = 0, after = 0;
  for (const record::ActionFeatures& f : r.features) {
    const auto it = f.models.find("Gripper(Robot)");
    if (it == f.models.end()) continue;
    ASSERT_EQ(it->second.size(), f.times_s.size());
    for (std::size_t t = 0; t < f.times_s.size(); ++t) {
      if (it->second[t] != off_command) continue;
      ++(f.times_s[t] < start_s ? before : after);
      EXPECT_EQ(f.action_index, 4) << "off_command outside pick-up(blue_block) at " << f.times_s[t] << " s";
    }
  }
  EXPECT_EQ(before, 0);
  EXPECT_GE(after, 10) << "the fingers drift for a second or more before the grasp";
}

// --profile times the stages and changes nothing else: the record equals the unprofiled
// one's once profile and wall time are set aside, every stage ran (but the observer's: there
// is none), the per-tick stages ran
// once per tick, and no stage took longer than the episode (the stages do not overlap, so
// their sum cannot exceed it either).
TEST(EpisodeLoop, ProfileTimesEveryStageAndChangesNothingElse) {
  const Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_weak_transport.yaml"));
  EpisodeRunner runner(DefaultParams());
  EpisodeOptions profiled;
  profiled.profile = true;
  record::EpisodeRecord with = runner.Run(scenario, scenario.seed, 0, profiled);
  record::EpisodeRecord without = runner.Run(scenario, scenario.seed, 0);
  ASSERT_TRUE(with.profile.has_value());
  EXPECT_FALSE(without.profile.has_value());
  const record::EpisodeProfile profile = *with.profile;
  with.profile.reset();
  with.wall_time_s = without.wall_time_s = 0.0;
  EXPECT_EQ(with, without);
  ASSERT_EQ(profile.stages.size(), 11u);
  EXPECT_EQ(profile.stages.back().stage, "observer (video)");
  EXPECT_EQ(profile.stages.back().calls, 0);  // no observer
  double wall = 0.0;
  for (const record::ProfileStage& s : profile.stages) {
    if (&s != &profile.stages.back()) {
      EXPECT_GT(s.calls, 0) << s.stage;
    }
    EXPECT_GE(s.wall_s, 0.0) << s.stage;
    EXPECT_LE(s.wall_s, profile.wall_s) << s.stage;
    wall += s.wall_s;
  }
  EXPECT_LE(wall, profile.wall_s * (1.0 + 1e-9));
  for (const char* per_tick : {"render", "self filter", "depth noise", "perception"}) {
    const auto it = std::find_if(profile.stages.begin(), profile.stages.end(),
                                 [per_tick](const record::ProfileStage& s) { return s.stage == per_tick; });
    ASSERT_NE(it, profile.stages.end()) << per_tick;
    EXPECT_EQ(it->calls, with.ticks) << per_tick;
  }
}

TEST(EpisodeLoop, FramesWritesImagesCloudsAndPredicatesPerTick) {
  const std::string dir = MakeTempDir("frames");
  Scenario scenario = LoadScenario(SourcePath("scenarios/transport.yaml"));
  scenario.plan.resize(1);  // move-to-obj only: a few dozen ticks
  EpisodeRunner runner(DefaultParams());
  EpisodeOptions options;
  options.frames_dir = dir;
  const nlohmann::json r = record::ToJson(runner.Run(scenario, 7, 0, options));
  const int ticks = r["ticks"].get<int>();
  ASSERT_GT(ticks, 5);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 4 * ticks);
  for (const char* suffix : {"_rgb.png", "_depth.png", "_cloud.pcd", "_predicates.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/tick_00003" + suffix)) << suffix;
  }
  std::ifstream in(dir + "/tick_00003_predicates.json");
  const nlohmann::json p = nlohmann::json::parse(in);
  EXPECT_EQ(p["tick"], 3);
  EXPECT_TRUE(p.contains("objects") && p.contains("segments") && p.contains("handempty"));
}

// The isolator sees only predicates: the trace of its inputs, replayed by `isolate`
// without any fault ground truth, gives exactly the in-loop candidates, after the diagnostic
// look (whose ticks the trace holds as the step `observe`) and at detection.
TEST(EpisodeLoop, InLoopIsolationEqualsReplayOfPredicatesAlone) {
  const std::string dir = MakeTempDir("trace");
  const Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_weak_transport.yaml"));
  const isolation::IsolatorParams params = DefaultParams();
  EpisodeRunner runner(params);
  EpisodeOptions options;
  options.trace_path = dir + "/trace.jsonl";
  const nlohmann::json r = record::ToJson(runner.Run(scenario, scenario.seed, 0, options));
  ASSERT_FALSE(r["detection"].is_null()) << "the weak grip drops the box: " << r.dump(2);

  const record::TraceFile file = record::LoadTraceFile(options.trace_path);
  const isolation::IsolatorModel model(params, file.trace.objects);
  const isolation::ReplayResult replay = isolation::Replay(model, file.trace);
  ASSERT_TRUE(replay.failure_detected);
  EXPECT_EQ(replay.failed_action, r["detection"]["action_index"].get<int>());
  auto expect_same = [&](const isolation::IsolationResult& res, const char* mode, bool at_detection = false) {
    const auto& listed = at_detection ? r["isolation"]["at_detection"][mode] : r["isolation"][mode];
    for (const isolation::ModelBelief& b : res.beliefs) {
      bool found = false;
      for (const auto& c : listed) {
        if (c["model"] == b.name) {
          found = true;
          EXPECT_DOUBLE_EQ(c["probability"].get<double>(), b.probability) << mode << " " << b.name;
        }
      }
      EXPECT_TRUE(found) << mode << " " << b.name;
    }
    ASSERT_FALSE(res.beliefs.empty());
    EXPECT_EQ(listed[0]["model"], res.beliefs[0].name) << mode;
  };
  expect_same(replay.exact, "exact");
  expect_same(replay.paper, "paper");
  expect_same(replay.flat, "flat");
  expect_same(replay.relation_only, "relation_only");
  ASSERT_TRUE(replay.looked);
  ASSERT_FALSE(r["isolation"]["at_detection"].is_null());
  EXPECT_EQ(replay.actions.back().action, isolation::kObserveAction);
  EXPECT_GT(replay.actions.back().num_ticks, 5) << "a look of a second at 10 Hz";
  expect_same(replay.exact_at_detection, "exact", true);
  expect_same(replay.paper_at_detection, "paper", true);
  expect_same(replay.flat_at_detection, "flat", true);
  expect_same(replay.relation_only_at_detection, "relation_only", true);
}

// Without the look (monitor.look off, as a campaign's diagnostic_look: false) the episode
// stops at the detection and isolates there.
TEST(EpisodeLoop, WithoutTheLookIsolationIsAtDetection) {
  Scenario scenario = LoadScenario(SourcePath("scenarios/faults/gripper_weak_transport.yaml"));
  EpisodeRunner runner(DefaultParams());
  const record::EpisodeRecord looked = runner.Run(scenario, scenario.seed, 0, {});
  scenario.monitor.look = false;
  const record::EpisodeRecord direct = runner.Run(scenario, scenario.seed, 0, {});
  ASSERT_TRUE(direct.detection && looked.detection);
  EXPECT_EQ(direct.detection, looked.detection);
  EXPECT_TRUE(direct.isolation->at_detection.empty());
  EXPECT_EQ(direct.isolation->isolators, looked.isolation->at_detection);
  EXPECT_LT(direct.sim_time_s, looked.sim_time_s);
}

// Parameters are checked against a scenario before any episode: a missing relation row, a
// row relating a model to an argument the action lacks, the look without its `observe` row,
// detection_checks without one of the monitor's checks; each named.
TEST(CheckParamsFitScenario, NamesWhatThePlanNeedsAndTheParametersLack) {
  const Scenario transport = LoadScenario(SourcePath("scenarios/transport.yaml"));
  const isolation::IsolatorParams good = isolation::LoadParamsFile(SourcePath("scenarios/params/handset.yaml"));
  EXPECT_NO_THROW(CheckParamsFitScenario(good, transport));
  const auto message = [&](const isolation::IsolatorParams& p, const Scenario& s) -> std::string {
    try {
      CheckParamsFitScenario(p, s);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  isolation::IsolatorParams p = good;
  p.relations.erase("pick-up");
  EXPECT_EQ(message(p, transport), "scenario 'transport', plan[1]: the parameters' relation table has no 'pick-up' row");
  p = good;
  p.relations["put-down"].push_back({isolation::FailureType::kVision, 1});
  EXPECT_EQ(message(p, transport),
            "scenario 'transport', plan[3]: the relation table's 'put-down' row relates vision to object argument 2, but "
            "the action has 1");
  p = good;
  p.relations.erase(isolation::kObserveAction);
  EXPECT_EQ(message(p, transport),
            "scenario 'transport': the diagnostic look (monitor.look): the parameters' relation table has no 'observe' row");
  Scenario without_look = transport;
  without_look.monitor.look = false;
  EXPECT_NO_THROW(CheckParamsFitScenario(p, without_look));
  p = good;
  p.detection_checks = {"effect", "held"};
  EXPECT_EQ(message(p, transport), "the parameters' detection_checks lack 'grip', a check of the monitor");
}

}  // namespace
}  // namespace faultline::testbed
