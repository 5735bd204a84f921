// Closed loop: with `control: perceived` (the default) the controllers aim where the robot's
// perception and world model put the objects, so each fault has the consequence it would
// have on a real robot; `control: oracle` hands them the true objects through the believed
// base pose. Each case runs a seeded scene with and without its fault (and in both modes
// where they differ) and checks the ground truth of what the robot did.
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "faultline/common/data_paths.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/testbed/episode_loop.h"
#include "faultline/testbed/scenario_loader.h"
#include "test_paths.h"

namespace faultline::testbed {
namespace {

using faultline::testing::SourcePath;

// Two 5 cm boxes and the bundled robot; `extra` adds the plan and the faults.
Scenario TwoBoxes(const std::string& green_pose, const std::string& extra, ControlMode control) {
  const std::string text = R"(name: closed_loop
seed: 3
robot: {urdf: ../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
objects:
  - {name: red_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.9, 0.1, 0.1], friction: 0.8,
     pose: [1.2, 0.0, 0.025, 0.0]}
  - {name: green_box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, color: [0.1, 0.8, 0.2], friction: 0.8,
     pose: )" + green_pose + "}\n" + extra;
  Scenario s = LoadScenarioFromString(text, "closed_loop.yaml", SourcePath("scenarios"));
  s.control = control;
  return s;
}

record::EpisodeRecord RunEpisode(const Scenario& scenario) {
  EpisodeRunner runner(isolation::LoadParamsFile(common::DefaultParamsPath()));
  return runner.Run(scenario, scenario.seed, 0);
}

// The consequence of a fault shows only if nothing stops the action first: the monitor's
// per-tick invariants do (the detection tests), so these runs debounce them away.
Scenario WithoutInvariants(Scenario s) {
  s.monitor.debounce_ticks = std::numeric_limits<int>::max();
  return s;
}

double HeightOf(const record::EpisodeRecord& r, const std::string& object) {
  for (const record::ObjectPose& o : r.objects) {
    if (o.name == object) return o.p_W[2];
  }
  ADD_FAILURE() << object << " not in the record";
  return 0.0;
}

std::string Truths(const record::EpisodeRecord& r) {
  std::string out;
  for (const record::ActionOutcome& a : r.actions) out += "\n  " + a.action + ": truth " + a.truth + " " + a.reason;
  return out;
}

// Red is in view from the start, green far to the left, outside it. Red takes green's
// colour from the first step on: the detector calls it green_box.
constexpr const char* kGreenAside = "[0.3, 1.2, 0.025, 0.0]";
constexpr const char* kFetchGreen = "plan: [move-to-obj(green_box), pick-up(green_box)]\n";
constexpr const char* kRedLooksGreen =
    "faults:\n  - {type: vision, target: red_box, mode: misidentify, as: green_box, onset: {action: 0, time_s: 0.0},"
    " persistent: true}\n";

TEST(ClosedLoop, MisidentifiedObjectIsTheOneTheRobotReachesFor) {
  const record::EpisodeRecord faulted = RunEpisode(TwoBoxes(kGreenAside, std::string(kFetchGreen) + kRedLooksGreen,
                                                     ControlMode::kPerceived));
  ASSERT_EQ(faulted.actions.size(), 2u);
  EXPECT_EQ(faulted.actions[0].truth, "failure") << "drove to the impostor" << Truths(faulted);
  EXPECT_GT(HeightOf(faulted, "red_box"), 0.2) << "picked the impostor up" << Truths(faulted);
  EXPECT_LT(HeightOf(faulted, "green_box"), 0.03) << Truths(faulted);

  // The same fault with the oracle: the robot fetches the real green box.
  const record::EpisodeRecord oracle = RunEpisode(TwoBoxes(kGreenAside, std::string(kFetchGreen) + kRedLooksGreen,
                                                    ControlMode::kOracle));
  for (const record::ActionOutcome& a : oracle.actions) EXPECT_EQ(a.truth, "success") << a.action << Truths(oracle);
  EXPECT_GT(HeightOf(oracle, "green_box"), 0.2) << Truths(oracle);

  // Without the fault, perception in the loop fetches it too.
  const record::EpisodeRecord clean = RunEpisode(TwoBoxes(kGreenAside, kFetchGreen, ControlMode::kPerceived));
  for (const record::ActionOutcome& a : clean.actions) EXPECT_EQ(a.truth, "success") << a.action << Truths(clean);
}

// Green lies behind the robot's left once it stands at red: seen at the first look, out of
// view after. A 60 degree compass error there sends the robot to where it remembers green,
// in the wrong frame, and nothing in view corrects it.
constexpr const char* kGreenBehind = "[0.2, 0.8, 0.025, 0.0]";
constexpr const char* kVisitBoth = "plan: [move-to-obj(red_box), move-to-obj(green_box)]\n";
constexpr const char* kCompassJump =
    "faults:\n  - {type: localization, mode: jump, intensity: 0.0, yaw_deg: 60, onset: {action: 1, time_s: 0.0},"
    " persistent: true}\n";

TEST(ClosedLoop, LocalizationErrorSendsTheRobotBesideAnObjectOutOfView) {
  const Scenario scenario = TwoBoxes(kGreenBehind, std::string(kVisitBoth) + kCompassJump, ControlMode::kPerceived);
  const record::EpisodeRecord faulted = RunEpisode(WithoutInvariants(scenario));
  ASSERT_EQ(faulted.actions.size(), 2u);
  EXPECT_EQ(faulted.actions[0].truth, "success") << Truths(faulted);
  EXPECT_EQ(faulted.actions[1].truth, "failure") << "stopped beside green" << Truths(faulted);
  // The monitor sees red where it should not be as the robot turns on its wrong heading.
  const record::EpisodeRecord watched = RunEpisode(scenario);
  ASSERT_TRUE(watched.detection) << Truths(watched);
  EXPECT_EQ(watched.detection->check, "still") << watched.detection->reason;
  EXPECT_EQ(watched.detection->action_index, 1);

  const record::EpisodeRecord clean = RunEpisode(TwoBoxes(kGreenBehind, kVisitBoth, ControlMode::kPerceived));
  for (const record::ActionOutcome& a : clean.actions) EXPECT_EQ(a.truth, "success") << a.action << Truths(clean);
}

// The bundled scene: the box is pushed 0.3 m aside a second into the approach. With
// perception in the loop the robot sees it go and follows; the oracle aims once, at the
// start of the drive, and stops where the box was. The monitor sees the target move.
TEST(ClosedLoop, ObjectMovedDuringTheApproachIsFollowedAndSeen) {
  Scenario s = LoadScenario(SourcePath("scenarios/faults/external_move_transport.yaml"));
  s.control = ControlMode::kPerceived;
  const record::EpisodeRecord perceived = RunEpisode(WithoutInvariants(s));
  EXPECT_EQ(perceived.actions.at(0).truth, "success") << Truths(perceived);
  EXPECT_EQ(perceived.actions.at(1).truth, "success") << "and grasps it where it is now" << Truths(perceived);
  const record::EpisodeRecord watched = RunEpisode(s);
  ASSERT_TRUE(watched.detection) << Truths(watched);
  EXPECT_EQ(watched.detection->check, "still") << watched.detection->reason;
  EXPECT_EQ(watched.detection->action_index, 0);
  s.control = ControlMode::kOracle;
  const record::EpisodeRecord oracle = RunEpisode(WithoutInvariants(s));
  EXPECT_EQ(oracle.actions.at(0).truth, "failure") << Truths(oracle);
}

// Pushed 12 cm aside while the gripper opens: the grasp was planned on the last sight of
// the box before the hand came over it, so the fingers close on nothing.
TEST(ClosedLoop, ObjectMovedOnceTheGraspIsPlannedLeavesTheGripperEmpty) {
  const std::string plan = "plan: [move-to-obj(red_box), pick-up(red_box)]\n";
  const std::string push =
      "faults:\n  - {type: external, target: red_box, mode: move, offset: [0.0, 0.12], onset: {action: 1, time_s: 0.1},"
      " persistent: true}\n";
  const record::EpisodeRecord faulted =
      RunEpisode(WithoutInvariants(TwoBoxes(kGreenAside, plan + push, ControlMode::kPerceived)));
  ASSERT_EQ(faulted.actions.size(), 2u);
  EXPECT_EQ(faulted.actions[0].truth, "success") << Truths(faulted);
  EXPECT_EQ(faulted.actions[1].truth, "failure") << Truths(faulted);
  EXPECT_LT(HeightOf(faulted, "red_box"), 0.03) << "still on the floor" << Truths(faulted);
  ASSERT_TRUE(faulted.detection) << "the pads feel nothing";
  EXPECT_EQ(faulted.detection->action_index, 1);

  const record::EpisodeRecord clean = RunEpisode(TwoBoxes(kGreenAside, plan, ControlMode::kPerceived));
  EXPECT_GT(HeightOf(clean, "red_box"), 0.2) << Truths(clean);
}

// The record says which mode ran (the report groups by it).
TEST(ClosedLoop, RecordNamesTheControlMode) {
  const std::string plan = "plan: [move-to-obj(red_box)]\n";
  EXPECT_EQ(RunEpisode(TwoBoxes(kGreenAside, plan, ControlMode::kPerceived)).control, "perceived");
  EXPECT_EQ(RunEpisode(TwoBoxes(kGreenAside, plan, ControlMode::kOracle)).control, "oracle");
}

}  // namespace
}  // namespace faultline::testbed
