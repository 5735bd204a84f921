// Whole episodes of the bundled scenarios: success rates, determinism, grasping.
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/sim/episode.h"
#include "faultline/common/data_paths.h"
#include "faultline/testbed/scenario_runs.h"
#include "faultline/testbed/scenario_loader.h"
#include "bundled_scenario.h"
#include "test_paths.h"

namespace faultline::sim {
namespace {

using faultline::testing::LoadBundledScenario;
using faultline::testing::LoadedScenario;
using faultline::testing::SourcePath;
using ::testing::AnyOf;
using ::testing::HasSubstr;

class BundledScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledScenario, FaultFreeSucceedsOnAtLeast98Of100JitteredSeeds) {
  const LoadedScenario l = LoadBundledScenario(GetParam());
  ASSERT_GT(l.scenario.jitter.position_m, 0.0) << "the bundled scenarios jitter object poses";
  int succeeded = 0;
  std::string failures;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const EpisodeResult r = RunEpisode(l.scenario, l.robot, seed);
    if (r.status == EpisodeStatus::kSucceeded) {
      ++succeeded;
      continue;
    }
    failures += "\n  seed " + std::to_string(seed) + ": " + EpisodeStatusName(r.status) + " " + r.invalid_reason;
    if (!r.actions.empty()) failures += r.actions.back().action + ": " + r.actions.back().reason;
  }
  RecordProperty("succeeded_of_100", succeeded);
  EXPECT_GE(succeeded, 98) << failures;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BundledScenario, ::testing::Values("transport", "blocks_tower", "table"));

TEST(Episode, SameSeedGivesIdenticalJsonRecords) {
  testbed::ScenarioRunOptions options;
  options.scenario_path = SourcePath("scenarios/transport.yaml");
  options.seed = 3;
  nlohmann::json a = record::ToJson(testbed::RunScenarioFile(options));
  nlohmann::json b = record::ToJson(testbed::RunScenarioFile(options));
  a.erase("wall_time_s");
  b.erase("wall_time_s");
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(a["status"], "succeeded");
  options.seed = 4;
  nlohmann::json c = record::ToJson(testbed::RunScenarioFile(options));
  EXPECT_NE(a["objects"].dump(), c["objects"].dump()) << "another seed jitters the box elsewhere";
}

TEST(Episode, JitterStaysWithinItsBounds) {
  const LoadedScenario l = LoadBundledScenario("blocks_tower");
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<ObjectSpec> objects = JitteredObjects(l.scenario, seed);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Eigen::Vector3d d = objects[i].p_WO - l.scenario.world.objects[i].p_WO;
      EXPECT_LE(d.head<2>().cwiseAbs().maxCoeff(), l.scenario.jitter.position_m);
      EXPECT_EQ(d.z(), 0.0);
      EXPECT_LE(std::abs(objects[i].yaw_rad - l.scenario.world.objects[i].yaw_rad), l.scenario.jitter.yaw_rad);
    }
  }
}

// Steps an episode, recording the held object's distance from the grasp frame and the
// pad forces while the plan's move-to-loc runs.
struct Carry {
  EpisodeResult result;
  double max_offset_m = 0.0;
  double min_pad_force_N = 1e9;
  bool carried = false;
};

Carry RunTransport(double grip_force_N) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.world.gripper.grip_force_N = grip_force_N;
  Episode episode(l.scenario, l.robot, 1);
  Carry c;
  while (!episode.done()) {
    episode.Step();
    if (episode.current_action() != 2 || episode.done()) continue;  // move-to-loc(dest)
    const World& w = episode.world();
    c.carried = true;
    c.max_offset_m = std::max(c.max_offset_m, (w.X_WG().translation() - w.X_WO(0).translation()).norm());
    c.min_pad_force_N = std::min({c.min_pad_force_N, w.pad_force_N(Finger::kLeft), w.pad_force_N(Finger::kRight)});
  }
  c.result = episode.result();
  return c;
}

TEST(Grasp, HundredGramBoxStaysInTheGripperThroughTheTransport) {
  const Carry c = RunTransport(15.0);
  ASSERT_EQ(c.result.status, EpisodeStatus::kSucceeded);
  ASSERT_TRUE(c.carried);
  // Held by friction only: the box may settle in the pads by a few millimetres, never 1 cm.
  EXPECT_LT(c.max_offset_m, 0.01);
  // Each finger motor presses with its force bound once the fingers stop on the box;
  // 20% covers the inertial loads of the carry.
  EXPECT_GT(c.min_pad_force_N, 0.8 * 15.0);
}

TEST(Grasp, BoxSlipsWhenTheGripForceIsBelowTheFrictionLimit) {
  // Holding needs 2 mu N >= m g: with mu = 1.5 (pad) x 0.8 (box) = 1.2 and m = 0.1 kg,
  // N >= 0.41 N. At 0.2 N the box must slide out during the lift or the carry.
  const Carry c = RunTransport(0.2);
  EXPECT_EQ(c.result.status, EpisodeStatus::kFailed);
  ASSERT_FALSE(c.result.actions.empty());
  const ActionRecord& failed = c.result.actions.back();
  EXPECT_THAT(failed.action, AnyOf(HasSubstr("pick-up"), HasSubstr("move-to-loc"), HasSubstr("put-down")));
  EXPECT_EQ(failed.status, ActionStatus::kFailure);
  EXPECT_THAT(c.result.final_objects.at(0).X_WO.translation().z(), ::testing::Lt(0.03)) << "back on the floor";
}

TEST(Episode, UnstackTakesTheTopBlockBackOff) {
  LoadedScenario l = LoadBundledScenario("blocks_tower");
  // green on red, then off again, and down on a free spot (put-down places in front of
  // the robot, where the red block would be without the move).
  l.scenario.locations["side"] = Pose2{0.3, -0.8, -1.0};
  l.scenario.plan = {{ActionType::kMoveToObj, {1}, ""}, {ActionType::kPickUp, {1}, ""},
                     {ActionType::kStack, {1, 0}, ""},  {ActionType::kUnstack, {1, 0}, ""},
                     {ActionType::kMoveToLoc, {}, "side"}, {ActionType::kPutDown, {1}, ""}};
  const EpisodeResult r = RunEpisode(l.scenario, l.robot, 1);
  ASSERT_EQ(r.status, EpisodeStatus::kSucceeded) << r.actions.back().action << ": " << r.actions.back().reason << r.invalid_reason;
  // Both blocks end on the floor (centre at half their 5 cm height; 1 mm as in the drop test).
  EXPECT_NEAR(r.final_objects[0].X_WO.translation().z(), 0.025, 1e-3);
  EXPECT_NEAR(r.final_objects[1].X_WO.translation().z(), 0.025, 1e-3);
}

TEST(Episode, PhysicsBlowUpEndsTheEpisodeAsInvalid) {
  LoadedScenario l = LoadBundledScenario("transport");
  // The base drives at up to 0.4 m/s; a 0.1 m/s bound trips the blow-up check.
  l.scenario.world.physics.max_speed_mps = 0.1;
  const EpisodeResult r = RunEpisode(l.scenario, l.robot, 1);
  EXPECT_EQ(r.status, EpisodeStatus::kInvalid);
  EXPECT_THAT(r.invalid_reason, HasSubstr("out of bounds"));
  ASSERT_EQ(r.final_objects.size(), 1u);
}

// The controllers' contract with ObjectBeliefs (the testbed's ObjectTracker implements it
// from perception): they aim at the belief, never at the truth, and refuse to touch what
// was never perceived.
class FixedBeliefs final : public ObjectBeliefs {
 public:
  explicit FixedBeliefs(ObjectBelief belief) : belief_(std::move(belief)) {}
  ObjectBelief Belief(int) const override { return belief_; }

 private:
  ObjectBelief belief_;
};

TEST(Controllers, DriveToWhereTheObjectIsBelievedNotWhereItIs) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.jitter = JitterParams{};
  l.scenario.plan.resize(1);  // move-to-obj(red_box)
  const Eigen::Vector3d p_true = l.scenario.world.objects[0].p_WO;
  const FixedBeliefs beliefs({Eigen::Isometry3d(Eigen::Translation3d(p_true + Eigen::Vector3d(0.0, 0.3, 0.0))), true, std::nullopt});
  Episode episode(l.scenario, l.robot, 1);
  episode.SetObjectBeliefs(&beliefs);
  while (!episode.done()) episode.Step();
  ASSERT_EQ(episode.result().actions.size(), 1u);
  EXPECT_EQ(episode.result().actions[0].status, ActionStatus::kFailure);
  EXPECT_THAT(episode.result().actions[0].reason, HasSubstr("not at reach"));
  // At reach of the believed box, facing it (the navigation's 3 mm arrival tolerance).
  const Pose2 base = episode.world().true_base_pose();
  const Eigen::Vector2d to_belief = (p_true + Eigen::Vector3d(0.0, 0.3, 0.0)).head<2>() - Eigen::Vector2d(base.x_m, base.y_m);
  EXPECT_NEAR(to_belief.norm(), l.scenario.manipulation.reach_m, 0.005);
  // Without beliefs the oracle drives to the box itself.
  EXPECT_EQ(RunEpisode(l.scenario, l.robot, 1).status, EpisodeStatus::kSucceeded);
}

TEST(Controllers, GraspOnANeverPerceivedObjectFailsWithThatReason) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.jitter = JitterParams{};
  l.scenario.plan.resize(2);  // move-to-obj(red_box), pick-up(red_box)
  // Where the task says it is, never seen: the drive goes there, the grasp does not start.
  const FixedBeliefs beliefs(
      {Eigen::Isometry3d(Eigen::Translation3d(l.scenario.world.objects[0].p_WO)), /*perceived=*/false, std::nullopt});
  Episode episode(l.scenario, l.robot, 1);
  episode.SetObjectBeliefs(&beliefs);
  episode.ContinueAfterFailure();
  while (!episode.done()) episode.Step();
  const EpisodeResult& r = episode.result();
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].status, ActionStatus::kSuccess) << r.actions[0].reason;
  EXPECT_EQ(r.actions[1].status, ActionStatus::kFailure);
  EXPECT_EQ(r.actions[1].reason, "object(red_box) was never perceived");
  EXPECT_LT(r.actions[1].end_s - r.actions[1].start_s, 0.1) << "fails as the phase starts";
}

TEST(Episode, InvalidControllerParamsAreAnError) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.navigation.max_speed_mps = 0.0;
  EXPECT_THROW({ Episode e(l.scenario, l.robot, 1); }, std::invalid_argument);
  l.scenario.navigation = NavigationParams{};
  l.scenario.manipulation.hand_speed_mps = -0.3;
  EXPECT_THROW({ Episode e(l.scenario, l.robot, 1); }, std::invalid_argument);
  l.scenario.manipulation = ManipulationParams{};
  l.scenario.success_checks.upright_tolerance_rad = 0.0;
  EXPECT_THROW({ Episode e(l.scenario, l.robot, 1); }, std::invalid_argument);
}

}  // namespace
}  // namespace faultline::sim
