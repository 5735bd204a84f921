// Fault injection against its contract (sim/faults.h): each mode's physical effect,
// manifestation, onsets, seeded draws and determinism.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/sim/camera.h"
#include "faultline/sim/episode.h"
#include "faultline/sim/faults.h"
#include "faultline/sim/world.h"
#include "faultline/testbed/scenario_loader.h"
#include "bundled_scenario.h"
#include "test_paths.h"

namespace faultline::sim {
namespace {

using faultline::testing::LoadBundledScenario;
using faultline::testing::LoadedScenario;
using faultline::testing::SourcePath;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

FaultSpec Fault(FaultType type, const std::string& mode, int action, double time_s = 0.0) {
  FaultSpec f;
  f.type = type;
  f.mode = mode;
  f.onset.action = action;
  f.onset.time_s = time_s;
  if (type == FaultType::kVision || type == FaultType::kExternal) f.target = 0;
  return f;
}

// The transport plan's actions: 0 move-to-obj, 1 pick-up, 2 move-to-loc, 3 put-down.
constexpr int kPickUp = 1;
constexpr int kMoveToLoc = 2;

// Steps a transport episode, recording what the tests look at per action.
struct Trace {
  EpisodeResult result;
  double max_hand_offset_during_carry_m = 0.0;  // box centre to grasp frame in move-to-loc
  double min_finger_q_during_pick_up_m = 1.0;
  double pad_force_at_pick_up_end_N = 0.0;  // the weaker pad's, on the step the pick-up ends
  bool fault_started_before_onset_action = false;
};

Trace RunTransport(const std::vector<FaultSpec>& faults, std::uint64_t seed = 1) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.faults = faults;
  Episode episode(l.scenario, l.robot, seed);
  Trace t;
  while (!episode.done()) {
    const int action = episode.current_action();
    episode.Step();
    const World& w = episode.world();
    for (const FaultRecord& r : episode.faults().records()) {
      if (r.started && action < r.spec.onset.action) t.fault_started_before_onset_action = true;
    }
    if (action == kPickUp) {
      t.min_finger_q_during_pick_up_m =
          std::min({t.min_finger_q_during_pick_up_m, w.finger_q_m(Finger::kLeft), w.finger_q_m(Finger::kRight)});
    }
    if (action == kMoveToLoc && !episode.done()) {
      t.max_hand_offset_during_carry_m =
          std::max(t.max_hand_offset_during_carry_m, (w.X_WG().translation() - w.X_WO(0).translation()).norm());
    }
    if (action == kPickUp && episode.current_action() != kPickUp) {
      t.pad_force_at_pick_up_end_N = std::min(w.pad_force_N(Finger::kLeft), w.pad_force_N(Finger::kRight));
    }
  }
  t.result = episode.result();
  return t;
}

TEST(GripperFault, WeakGripDuringTransportLetsTheBoxLeaveTheHand) {
  const Trace nominal = RunTransport({});
  ASSERT_EQ(nominal.result.status, EpisodeStatus::kSucceeded);
  // As in the grasp test: held by friction, the box settles by millimetres only.
  EXPECT_LT(nominal.max_hand_offset_during_carry_m, 0.01);

  FaultSpec weak = Fault(FaultType::kGripper, "weak", kMoveToLoc);
  // 0.15 N per finger, below the 0.41 N that holds 100 g (episode_test): the threshold
  // is at intensity 0.027 of 15 N; 0.05 (0.75 N) still holds the box through the carry.
  weak.intensity = 0.01;
  const Trace faulty = RunTransport({weak});
  EXPECT_EQ(faulty.result.status, EpisodeStatus::kFailed);
  // Out of the hand: its centre farther from the grasp frame than the 5 cm box's half-diagonal.
  ::testing::Test::RecordProperty("nominal_max_offset_m", std::to_string(nominal.max_hand_offset_during_carry_m));
  EXPECT_GT(faulty.max_hand_offset_during_carry_m, 0.05);
  ASSERT_EQ(faulty.result.faults.size(), 1u);
  EXPECT_TRUE(faulty.result.faults[0].started);
  EXPECT_TRUE(faulty.result.faults[0].manifested);
  EXPECT_EQ(faulty.result.actions.at(kMoveToLoc).start_s, faulty.result.faults[0].start_s);
  EXPECT_LT(faulty.result.final_objects.at(0).X_WO.translation().z(), 0.03) << "back on the floor";
}

TEST(GripperFault, NoCloseLeavesTheFingersOpenAndThePickUpFails) {
  const Trace t = RunTransport({Fault(FaultType::kGripper, "no_close", kPickUp)});
  EXPECT_EQ(t.result.status, EpisodeStatus::kFailed);
  ASSERT_EQ(t.result.actions.size(), 2u);
  EXPECT_EQ(t.result.actions.back().status, ActionStatus::kFailure);
  EXPECT_THAT(t.result.actions.back().reason, HasSubstr("not"));
  // Fully open is 0.05 m; without motor force the fingers stay within 5 mm of it
  // (the 5 cm box never gets gripped: closed on it they would be at 0.025 m).
  EXPECT_GT(t.min_finger_q_during_pick_up_m, 0.045);
  EXPECT_TRUE(t.result.faults.at(0).manifested) << "commanded closed around the box";
}

TEST(GripperFault, OnsetAtALaterActionDoesNotStartBeforeIt) {
  FaultSpec weak = Fault(FaultType::kGripper, "weak", kMoveToLoc);
  weak.intensity = 0.01;
  const Trace t = RunTransport({weak});
  EXPECT_FALSE(t.fault_started_before_onset_action);
  // The pick-up before the onset grips with the nominal 15 N (80% as in the grasp test).
  EXPECT_GT(t.pad_force_at_pick_up_end_N, 0.8 * 15.0);
  EXPECT_EQ(t.result.actions.at(kPickUp).status, ActionStatus::kSuccess);
}

TEST(GripperFault, DropDuringTransportReleasesTheBox) {
  const Trace t = RunTransport({Fault(FaultType::kGripper, "drop", kMoveToLoc, 1.0)});
  EXPECT_EQ(t.result.status, EpisodeStatus::kFailed);
  EXPECT_GT(t.max_hand_offset_during_carry_m, 0.05);
  EXPECT_TRUE(t.result.faults.at(0).manifested);
}

TEST(GripperFault, DropWithAnEmptyHandDoesNotManifest) {
  // During move-to-obj the fingers are open and nothing is between them; the fault
  // ends after 1 s, long before the pick-up.
  FaultSpec drop = Fault(FaultType::kGripper, "drop", 0);
  drop.persistent = false;
  drop.duration_s = 1.0;
  const Trace t = RunTransport({drop});
  EXPECT_EQ(t.result.status, EpisodeStatus::kSucceeded);
  EXPECT_TRUE(t.result.faults.at(0).started);
  EXPECT_FALSE(t.result.faults.at(0).manifested);
}

// A gripper fault manifests when it changes the force on an object the pads touch (or
// close on) by more than the pads resolve: a drop while the lifted box is held, not while
// the fingers are still closing, manifests; a weak grip of 0.999 (15 mN less than 15 N,
// under the pads' 50 mN noise) does not, though it acts on the held box all along.
TEST(GripperFault, ManifestsWhenItChangesTheForceOnTheObjectBeyondThePadsNoise) {
  const Trace drop = RunTransport({Fault(FaultType::kGripper, "drop", kPickUp, 5.0)});
  ASSERT_TRUE(drop.result.faults.at(0).started);
  EXPECT_TRUE(drop.result.faults.at(0).manifested);
  FaultSpec weak = Fault(FaultType::kGripper, "weak", kPickUp);
  weak.intensity = 0.999;
  const Trace t = RunTransport({weak});
  EXPECT_EQ(t.result.status, EpisodeStatus::kSucceeded);
  EXPECT_FALSE(t.result.faults.at(0).manifested);
}

// A plan of one move-to-loc(dest), with a fault from its start.
EpisodeResult RunMoveToLoc(const FaultSpec& fault, std::vector<double>* odometry_error_m = nullptr,
                           Pose2* final_true = nullptr, Pose2* final_believed = nullptr) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.plan = {{ActionType::kMoveToLoc, {}, "dest"}};
  l.scenario.faults = {fault};
  Episode episode(l.scenario, l.robot, 1);
  while (!episode.done()) {
    episode.Step();
    const Pose2 b = episode.world().base_pose();
    const Pose2 t = episode.world().true_base_pose();
    if (odometry_error_m) {
      odometry_error_m->insert(odometry_error_m->end(), {b.x_m - t.x_m, b.y_m - t.y_m, b.yaw_rad - t.yaw_rad});
    }
  }
  if (final_true) *final_true = episode.world().true_base_pose();
  if (final_believed) *final_believed = episode.world().base_pose();
  return episode.result();
}

TEST(LocalizationFault, BiasOffsetsTheOdometryByExactlyTheOffset) {
  FaultSpec bias = Fault(FaultType::kLocalization, "bias", 0);
  bias.intensity = 0.2;
  bias.direction_deg = 90.0;
  std::vector<double> error;
  Pose2 truth, believed;
  const EpisodeResult r = RunMoveToLoc(bias, &error, &truth, &believed);
  ASSERT_FALSE(error.empty());
  for (std::size_t k = 0; k < error.size(); k += 3) {
    // 1e-9: the offset is added in double precision to poses of order 1 m (error ~1e-16).
    ASSERT_NEAR(error[k], 0.0, 1e-9) << "step " << k / 3;
    ASSERT_NEAR(error[k + 1], 0.2, 1e-9) << "step " << k / 3;
    ASSERT_NEAR(error[k + 2], 0.0, 1e-9) << "step " << k / 3;
  }
  // The robot believes it reached dest (2.0, -0.5) within the navigation's 3 mm, so in
  // truth it stands 0.2 m short in y and the ground-truth check fails.
  EXPECT_NEAR(believed.x_m, 2.0, 0.003);
  EXPECT_NEAR(believed.y_m, -0.5, 0.003);
  EXPECT_NEAR(truth.y_m, -0.7, 0.003);
  EXPECT_EQ(r.status, EpisodeStatus::kFailed);
  EXPECT_THAT(r.actions.at(0).reason, HasSubstr("base is off the location"));
  EXPECT_TRUE(r.faults.at(0).manifested);
}

TEST(LocalizationFault, BiasPresentFromTheStartStillPicksUpTheBox) {
  // The box is perceived in the believed frame: a constant error moves it with the
  // robot, so the robot still reaches it and picks it up; only the move-to-loc goal,
  // a world location, is missed.
  FaultSpec bias = Fault(FaultType::kLocalization, "bias", 0);
  bias.intensity = 0.2;
  bias.direction_deg = 45.0;
  const Trace t = RunTransport({bias});
  ASSERT_GE(t.result.actions.size(), 3u);
  EXPECT_EQ(t.result.actions[0].status, ActionStatus::kSuccess) << t.result.actions[0].reason;
  EXPECT_EQ(t.result.actions[1].status, ActionStatus::kSuccess) << t.result.actions[1].reason;
  EXPECT_EQ(t.result.actions[2].status, ActionStatus::kFailure);
}

TEST(LocalizationFault, JumpDuringTheApproachMakesTheRobotMissTheBox) {
  // A jump that starts mid-action changes where the robot thinks it is, not where it
  // saw the box: it ends facing the wrong spot.
  FaultSpec jump = Fault(FaultType::kLocalization, "jump", 0, 1.0);
  jump.intensity = 0.15;
  jump.direction_deg = -90.0;
  jump.yaw_deg = 10.0;
  const Trace t = RunTransport({jump});
  ASSERT_FALSE(t.result.actions.empty());
  EXPECT_EQ(t.result.actions[0].status, ActionStatus::kFailure);
  EXPECT_EQ(t.result.status, EpisodeStatus::kFailed);
  EXPECT_NEAR(t.result.faults.at(0).start_s, 1.0, 1e-9);
}

TEST(LocalizationFault, OnsetTimeWithinTheActionIsRespected) {
  FaultSpec bias = Fault(FaultType::kLocalization, "bias", 0, 1.0);
  bias.intensity = 0.1;
  std::vector<double> error;
  const EpisodeResult r = RunMoveToLoc(bias, &error);
  const double dt_s = 1.0 / 240.0;
  for (std::size_t k = 0; k < error.size(); k += 3) {
    // Step k ran from k dt to (k + 1) dt; the onset at 1.0 s applies from step 240 on.
    const double step_start_s = static_cast<double>(k / 3) * dt_s;
    ASSERT_EQ(error[k] != 0.0, step_start_s >= 1.0 - 1e-9) << "step " << k / 3;
  }
  EXPECT_NEAR(r.faults.at(0).start_s, 1.0, 1e-9);
}

TEST(LocalizationFault, DriftGrowsAtItsRateAndTheRobotStillArrivesInBelief) {
  FaultSpec drift = Fault(FaultType::kLocalization, "drift", 0);
  // 3 mm/s along +x. The navigation's proportional gain (1.5/s) chases a drifting
  // estimate with a lag of rate / gain = 2 mm, inside its 3 mm arrival tolerance;
  // faster drifts keep it chasing until the time limit (also a failure to arrive).
  drift.intensity = 0.003;
  std::vector<double> error;
  Pose2 truth, believed;
  const EpisodeResult r = RunMoveToLoc(drift, &error, &truth, &believed);
  ASSERT_GT(error.size(), 3u);
  const double duration_s = r.sim_time_s;
  // The last step saw the error of its start time: rate x (duration - dt).
  EXPECT_NEAR(error[error.size() - 3], 0.003 * (duration_s - 1.0 / 240.0), 1e-9);
  EXPECT_NEAR(believed.x_m, 2.0, 0.003) << r.actions.at(0).reason;
  EXPECT_NEAR(truth.x_m, 2.0 - 0.003 * (duration_s - 1.0 / 240.0), 0.003);
  EXPECT_TRUE(r.faults.at(0).manifested);
}

// A box far in front of the robot, a world without controllers, and an injector.
class WorldFault : public ::testing::Test {
 protected:
  WorldConfig Config() const {
    WorldConfig c;
    ObjectSpec box;
    box.name = "box";
    box.p_WO = Eigen::Vector3d(3.0, 0.0, 0.025);
    box.rgb = Eigen::Vector3f(0.9f, 0.1f, 0.1f);
    c.objects.push_back(box);
    ObjectSpec other = box;
    other.name = "other";
    other.p_WO = Eigen::Vector3d(1.2, 0.3, 0.025);
    other.rgb = Eigen::Vector3f(0.1f, 0.2f, 0.9f);
    c.objects.push_back(other);
    return c;
  }
  // Steps with the injector as sim::Episode does (action 0 from t = 0).
  static void Run(World* world, FaultInjector* faults, double until_s) {
    while (world->time_s() < until_s - 1e-9) {
      faults->BeforeStep(world, 0, 0.0);
      world->Step();
      faults->AfterStep(*world);
    }
  }
  robots::RobotModel robot_ = robots::LoadRobotModel(SourcePath("robots/urdf/faultline_mm.urdf"));
};

TEST_F(WorldFault, ExternalMoveSlidesTheBoxByTheOffsetThroughPhysics) {
  World world(Config(), robot_);
  FaultSpec move = Fault(FaultType::kExternal, "move", 0, 0.5);
  move.offset_m = Eigen::Vector2d(0.3, 0.2);
  FaultInjector faults({move}, 1);
  const Eigen::Vector3d p0 = world.X_WO(0).translation();
  const Eigen::Vector3d goal = p0 + Eigen::Vector3d(0.3, 0.2, 0.0);
  double first_far_s = -1.0;  // first time 90% of the way
  double max_speed_mps = 0.0;
  while (world.time_s() < 6.0) {
    Run(&world, &faults, world.time_s() + world.dt_s());
    const Eigen::Vector3d p = world.X_WO(0).translation();
    if (first_far_s < 0.0 && (p - p0).head<2>().norm() > 0.9 * 0.3606) first_far_s = world.time_s();
    max_speed_mps = std::max(max_speed_mps, world.object_velocity_mps(0).norm());
    if (world.time_s() < 0.5 - 1e-9) {
      ASSERT_LT((p - p0).norm(), 1e-3) << "before the onset";
    }
  }
  // The agent pushes at 0.25 m/s: 0.36 m takes 1.4 s after the 0.5 s onset; a
  // teleport would take one step. Tolerances: > 0.1 s as the contract asks, speed a
  // little above the set point's for the PD's transient.
  ::testing::Test::RecordProperty("time_to_90_percent_s", std::to_string(first_far_s - 0.5));
  ::testing::Test::RecordProperty("max_speed_mps", std::to_string(max_speed_mps));
  const double goal_error_m = (world.X_WO(0).translation() - goal).head<2>().norm();
  ::testing::Test::RecordProperty("goal_error_m", std::to_string(goal_error_m));
  EXPECT_GT(first_far_s - 0.5, 0.1);
  EXPECT_LT(max_speed_mps, 0.5);
  const Eigen::Isometry3d X = world.X_WO(0);
  // Within 2 cm of the goal (the agent stops within 1 cm, plus settling), still upright.
  EXPECT_LT(goal_error_m, 0.02);
  EXPECT_NEAR(X.translation().z(), 0.025, 1e-3);
  EXPECT_GT(X.linear()(2, 2), std::cos(5.0 * kPi / 180.0));
  EXPECT_TRUE(faults.records()[0].manifested);
  EXPECT_LT((world.X_WO(1).translation() - Config().objects[1].p_WO).norm(), 1e-3) << "the other box stays";
}

TEST_F(WorldFault, ExternalRemoveLiftsTheBoxOutOfTheWorkspace) {
  World world(Config(), robot_);
  FaultSpec remove = Fault(FaultType::kExternal, "remove", 0);
  remove.offset_m = Eigen::Vector2d(0.0, 0.5);
  FaultInjector faults({remove}, 1);
  const Eigen::Vector3d p0 = world.X_WO(0).translation();
  Run(&world, &faults, 10.0);  // 2 m up and 0.5 m across at 0.5 m/s: 5 s
  const Eigen::Vector3d p = world.X_WO(0).translation();
  ::testing::Test::RecordProperty("height_m", std::to_string(p.z()));
  // Above the camera (1.2 m) and the arm, 0.5 m to the side; 5 cm for the PD's sag
  // under gravity compensation errors.
  EXPECT_GT(p.z(), world.X_WC().translation().z() + 0.5);
  EXPECT_LT((p.head<2>() - (p0.head<2>() + Eigen::Vector2d(0.0, 0.5))).norm(), 0.05);
  EXPECT_TRUE(faults.records()[0].manifested);
}

TEST_F(WorldFault, IntermittentRemoveDropsTheBoxWhenItEnds) {
  World world(Config(), robot_);
  FaultSpec remove = Fault(FaultType::kExternal, "remove", 0);
  remove.persistent = false;
  remove.duration_s = 1.0;  // lifted by about 0.5 m, then let go
  FaultInjector faults({remove}, 1);
  Run(&world, &faults, 4.0);
  EXPECT_NEAR(world.X_WO(0).translation().z(), 0.025, 0.03) << "back on the floor (on some face)";
}

TEST_F(WorldFault, ExternalKnockTipsTheBoxOver) {
  World world(Config(), robot_);
  FaultSpec knock = Fault(FaultType::kExternal, "knock", 0);
  knock.offset_m = Eigen::Vector2d(0.0, 1.0);  // toward +y
  FaultInjector faults({knock}, 1);
  Run(&world, &faults, 4.0);
  const Eigen::Isometry3d X = world.X_WO(0);
  ::testing::Test::RecordProperty("up_axis_z", std::to_string(X.linear()(2, 2)));
  // Tipped as the success checks judge it (its up axis more than 10 degrees off),
  // and resting again (on a side face, at half its height).
  EXPECT_LT(X.linear()(2, 2), std::cos(10.0 * kPi / 180.0));
  EXPECT_NEAR(X.translation().z(), 0.025, 2e-3);
  EXPECT_GT(X.translation().y(), 0.01) << "fell toward the knock's direction";
  EXPECT_LT(world.object_velocity_mps(0).norm(), 0.01);
  EXPECT_TRUE(faults.records()[0].manifested);
}

// The ground truth judges a put-down by how the object stands, not by which face is down:
// a knocked cube lies on a side face, which stands as its base face would (every face is
// the same); a box twice as tall lies on its side, and is tipped over.
TEST_F(WorldFault, KnockedCubeStandsOnItsSideATallBoxIsTippedOver) {
  for (const double height_m : {0.05, 0.1}) {
    WorldConfig c = Config();
    c.objects[0].size_m.z() = height_m;
    c.objects[0].p_WO.z() = height_m / 2.0;
    World world(c, robot_);
    FaultSpec knock = Fault(FaultType::kExternal, "knock", 0);
    knock.offset_m = Eigen::Vector2d(0.0, 1.0);
    FaultInjector faults({knock}, 1);
    Run(&world, &faults, 4.0);
    const Eigen::Isometry3d X = world.X_WO(0);
    EXPECT_LT(std::abs(X.linear()(2, 2)), 0.1) << height_m << " m: its z axis is horizontal";
    EXPECT_NEAR(X.translation().z(), 0.025, 2e-3) << height_m << " m: resting on a 5 cm wide face";
    EXPECT_EQ(StandsUpright(c.objects[0], X.linear(), SuccessCheckParams{}), height_m == 0.05) << height_m << " m";
  }
}

TEST_F(WorldFault, ExternalKnockTopplesATower) {
  WorldConfig c = Config();
  c.objects[1].p_WO = Eigen::Vector3d(3.0, 0.0, 0.075);  // standing on the box
  World world(c, robot_);
  FaultSpec knock = Fault(FaultType::kExternal, "knock", 0);
  FaultInjector faults({knock}, 1);
  Run(&world, &faults, 4.0);
  EXPECT_LT(world.X_WO(1).translation().z(), 0.05) << "the top block is down on the floor";
}

TEST_F(WorldFault, NotYetStartedFaultsDoNothing) {
  std::vector<FaultSpec> later;
  for (FaultType type : {FaultType::kVision, FaultType::kGripper, FaultType::kLocalization, FaultType::kExternal}) {
    later.push_back(Fault(type, FaultModeNames(type).front(), 1));  // action 1 never comes
  }
  World world(Config(), robot_);
  FaultInjector faults(later, 1);
  Run(&world, &faults, 2.0);
  for (const FaultRecord& r : faults.records()) {
    EXPECT_FALSE(r.started) << FaultTypeName(r.spec.type);
    EXPECT_FALSE(r.manifested) << FaultTypeName(r.spec.type);
  }
  const Pose2 b = world.base_pose();
  const Pose2 t = world.true_base_pose();
  EXPECT_EQ(b.x_m, t.x_m);
  EXPECT_EQ(b.y_m, t.y_m);
  EXPECT_EQ(b.yaw_rad, t.yaw_rad);
  EXPECT_LT((world.X_WO(0).translation() - Config().objects[0].p_WO).norm(), 1e-3);
  RenderScene scene, perturbed;
  world.FillRenderScene(&scene);
  perturbed = scene;
  faults.PerturbScene(world, &perturbed);
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    EXPECT_EQ(scene.primitives[i].rgb, perturbed.primitives[i].rgb) << scene.primitives[i].name;
  }
}

TEST_F(WorldFault, BelievedObjectPoseKeepsItsPoseRelativeToTheBelievedBase) {
  World world(Config(), robot_);
  world.SetOdometryError(Pose2{0.3, -0.2, 0.4});
  auto planar = [](const Pose2& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
    return X;
  };
  const Pose2 b = world.base_pose();
  const Pose2 t = world.true_base_pose();
  EXPECT_NEAR(b.x_m - t.x_m, 0.3, 1e-12);
  EXPECT_NEAR(b.yaw_rad - t.yaw_rad, 0.4, 1e-12);
  for (int i = 0; i < world.num_objects(); ++i) {
    // The object as seen from the base is the same in belief and in truth.
    const Eigen::Isometry3d seen_believed = planar(b).inverse() * world.BelievedX_WO(i);
    const Eigen::Isometry3d seen_true = planar(t).inverse() * world.X_WO(i);
    EXPECT_TRUE(seen_believed.isApprox(seen_true, 1e-12));
  }
  world.SetOdometryError(Pose2{});
  EXPECT_TRUE(world.BelievedX_WO(0).isApprox(world.X_WO(0), 1e-15));
}

// What the episode loop's perception consumes by default: every 2nd pixel, returns to
// 3.5 m, and a vision fault manifests on 25 of them (PerceptionParams' defaults).
constexpr ConsumedPixels kConsumed{2, 3.5, 25};

// The colours of every primitive after PerturbScene, with the fault started; the perturbed
// scene is rendered from the robot's camera and observed (FaultInjector::ObserveFrame) as
// the episode loop does (it self-filters first: nothing of the robot is in front of these
// objects, and robot pixels never count).
std::vector<Eigen::Vector3f> Perturbed(World* world, FaultInjector* faults, RenderScene* original,
                                       const ConsumedPixels& consumed = kConsumed) {
  faults->BeforeStep(world, 0, 0.0);
  world->FillRenderScene(original);
  RenderScene scene = *original;
  faults->PerturbScene(*world, &scene);
  Camera camera(world->config().camera);
  faults->ObserveFrame(camera.Render(scene, world->X_WC()), consumed, world->time_s());
  std::vector<Eigen::Vector3f> out;
  for (const RenderPrimitive& p : scene.primitives) out.push_back(p.rgb);
  return out;
}

TEST_F(WorldFault, VisionDegradeBlendsOnlyTheTargetTowardTheGround) {
  World world(Config(), robot_);
  FaultSpec degrade = Fault(FaultType::kVision, "degrade", 0);
  degrade.target = 1;  // "other", in front of the robot
  degrade.intensity = 0.5;
  FaultInjector faults({degrade}, 1);
  RenderScene original;
  const std::vector<Eigen::Vector3f> rgb = Perturbed(&world, &faults, &original);
  const Eigen::Vector3f ground = original.primitives.front().rgb;
  ASSERT_EQ(original.primitives.front().shape, PrimitiveShape::kPlane);
  int changed = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const RenderPrimitive& p = original.primitives[i];
    if (p.object == 1) {
      ++changed;
      EXPECT_TRUE(rgb[i].isApprox(0.5f * p.rgb + 0.5f * ground)) << rgb[i].transpose();
    } else {
      EXPECT_EQ(rgb[i], p.rgb) << p.name;
    }
  }
  EXPECT_EQ(changed, 1);
  EXPECT_TRUE(faults.records()[0].manifested) << "the box at (1.2, 0.3) is in view";
}

TEST_F(WorldFault, VisionMisidentifyPaintsTheTargetInTheOtherObjectsColour) {
  World world(Config(), robot_);
  FaultSpec mis = Fault(FaultType::kVision, "misidentify", 0);
  mis.target = 1;
  mis.as_object = 0;
  FaultInjector faults({mis}, 1);
  RenderScene original;
  const std::vector<Eigen::Vector3f> rgb = Perturbed(&world, &faults, &original);
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const RenderPrimitive& p = original.primitives[i];
    EXPECT_EQ(rgb[i], p.object == 1 ? Config().objects[0].rgb : p.rgb) << p.name;
  }
}

TEST_F(WorldFault, VisionFaultOnAnObjectOutOfViewDoesNotManifest) {
  WorldConfig c = Config();
  c.objects[0].p_WO = Eigen::Vector3d(-2.0, 0.0, 0.025);  // behind the robot
  World world(c, robot_);
  FaultInjector faults({Fault(FaultType::kVision, "degrade", 0)}, 1);
  RenderScene original;
  Perturbed(&world, &faults, &original);
  EXPECT_TRUE(faults.records()[0].started);
  EXPECT_FALSE(faults.records()[0].manifested);
}

// Manifestation is measured on the pixels perception consumes: the target must show on at
// least min_pixels of them, within range, unoccluded, and the fault must change its colour.
TEST_F(WorldFault, VisionFaultManifestsOnlyOnPixelsPerceptionConsumes) {
  const auto manifests = [this](const WorldConfig& c, double intensity, const ConsumedPixels& consumed) {
    World world(c, robot_);
    FaultSpec degrade = Fault(FaultType::kVision, "degrade", 0);
    degrade.intensity = intensity;
    FaultInjector faults({degrade}, 1);
    RenderScene original;
    Perturbed(&world, &faults, &original, consumed);
    EXPECT_TRUE(faults.records()[0].started);
    return faults.records()[0].manifested;
  };
  WorldConfig ahead = Config();
  ahead.objects[0].p_WO = Eigen::Vector3d(1.6, -0.2, 0.025);  // "box", 2.1 m deep in the view
  EXPECT_TRUE(manifests(ahead, 1.0, kConsumed));
  // There a 5 cm cube shows on tens of consumed pixels, not ten thousand.
  EXPECT_FALSE(manifests(ahead, 1.0, {2, 3.5, 10000}));
  EXPECT_FALSE(manifests(ahead, 1.0, {2, 1.5, 25})) << "beyond perception's range";
  EXPECT_FALSE(manifests(ahead, 1e-4, kConsumed)) << "changes its colour by less than one 8-bit level";
  // At 3 m it shows on fewer consumed pixels than the smallest segment perception keeps.
  WorldConfig far = Config();
  EXPECT_FALSE(manifests(far, 1.0, kConsumed));
  EXPECT_TRUE(manifests(far, 1.0, {2, 3.5, 5}));
  // Behind a wall of the other object's between it and the camera: in the image, but hidden.
  WorldConfig hidden = ahead;
  hidden.objects[1].p_WO = Eigen::Vector3d(1.0, -0.13, 0.3);
  hidden.objects[1].size_m = Eigen::Vector3d(0.2, 0.4, 0.6);
  EXPECT_FALSE(manifests(hidden, 1.0, kConsumed));
}

// Whether flicker degraded the target on each of `frames` camera frames.
std::vector<bool> FlickerSequence(World* world, std::uint64_t seed, int frames) {
  FaultSpec flicker = Fault(FaultType::kVision, "flicker", 0);
  flicker.target = 1;
  flicker.intensity = 0.5;
  FaultInjector faults({flicker}, seed);
  std::vector<bool> fired;
  for (int k = 0; k < frames; ++k) {
    RenderScene original;
    const std::vector<Eigen::Vector3f> rgb = Perturbed(world, &faults, &original);
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      if (original.primitives[i].object == 1) fired.push_back(rgb[i] != original.primitives[i].rgb);
    }
  }
  return fired;
}

TEST_F(WorldFault, VisionFlickerIsSeeded) {
  World world(Config(), robot_);
  const std::vector<bool> a = FlickerSequence(&world, 1, 64);
  const std::vector<bool> b = FlickerSequence(&world, 1, 64);
  const std::vector<bool> c = FlickerSequence(&world, 2, 64);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // P = 0.5 per frame: 64 frames give 32 +- 4 (one standard deviation); 16 covers 4 sigma.
  const auto count = std::count(a.begin(), a.end(), true);
  EXPECT_GT(count, 16);
  EXPECT_LT(count, 48);
}

TEST_F(WorldFault, IntermittentVisionFaultEndsAfterItsDuration) {
  World world(Config(), robot_);
  FaultSpec degrade = Fault(FaultType::kVision, "degrade", 0);
  degrade.target = 1;
  degrade.persistent = false;
  degrade.duration_s = 0.5;
  FaultInjector faults({degrade}, 1);
  RenderScene original;
  // The scene's last primitive is the last object, the target.
  const Eigen::Vector3f during = Perturbed(&world, &faults, &original).back();
  EXPECT_NE(during, original.primitives.back().rgb);
  Run(&world, &faults, 0.5);
  const Eigen::Vector3f after = Perturbed(&world, &faults, &original).back();
  EXPECT_EQ(after, original.primitives.back().rgb);
}

TEST(Episode, SameScenarioFaultsAndSeedGiveIdenticalResults) {
  FaultSpec jump = Fault(FaultType::kLocalization, "jump", kMoveToLoc, 0.5);
  jump.intensity = 0.05;
  jump.yaw_deg = 3.0;
  FaultSpec move = Fault(FaultType::kExternal, "move", 0, 1.0);
  move.offset_m = Eigen::Vector2d(0.1, 0.05);
  FaultSpec weak = Fault(FaultType::kGripper, "weak", kMoveToLoc);
  weak.intensity = 0.3;
  auto run = [&](std::uint64_t seed) { return RunTransport({jump, move, weak}, seed).result; };
  const EpisodeResult a = run(3);
  const EpisodeResult b = run(3);
  ASSERT_EQ(a.actions.size(), b.actions.size());
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    EXPECT_EQ(a.actions[i].status, b.actions[i].status);
    EXPECT_EQ(a.actions[i].end_s, b.actions[i].end_s);
    EXPECT_EQ(a.actions[i].reason, b.actions[i].reason);
  }
  ASSERT_EQ(a.final_objects.size(), b.final_objects.size());
  for (std::size_t i = 0; i < a.final_objects.size(); ++i) {
    EXPECT_EQ(a.final_objects[i].X_WO.matrix(), b.final_objects[i].X_WO.matrix()) << "bit-identical";
  }
  ASSERT_EQ(a.faults.size(), 3u);
  for (std::size_t i = 0; i < a.faults.size(); ++i) {
    EXPECT_EQ(a.faults[i].started, b.faults[i].started);
    EXPECT_EQ(a.faults[i].start_s, b.faults[i].start_s);
    EXPECT_EQ(a.faults[i].manifested, b.faults[i].manifested);
  }
  EXPECT_TRUE(a.faults[1].manifested) << "the box was pushed 11 cm";
}

TEST(Episode, FaultThatDoesNotFitTheScenarioIsAnError) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.faults = {Fault(FaultType::kVision, "degrade", 7)};
  try {
    Episode episode(l.scenario, l.robot, 1);
    FAIL() << "expected FaultSpecError";
  } catch (const FaultSpecError& e) {
    EXPECT_EQ(e.field(), "onset.action");
    EXPECT_THAT(e.what(), HasSubstr("not in the plan of 4 actions"));
  }
}

TEST(Episode, ContinueAfterFailureRunsTheRestOfThePlan) {
  LoadedScenario l = LoadBundledScenario("transport");
  l.scenario.faults = {Fault(FaultType::kGripper, "no_close", kPickUp)};
  Episode episode(l.scenario, l.robot, 1);
  episode.ContinueAfterFailure();
  while (!episode.done()) episode.Step();
  const EpisodeResult& r = episode.result();
  EXPECT_EQ(r.status, EpisodeStatus::kFailed);
  ASSERT_EQ(r.actions.size(), 4u);
  EXPECT_EQ(r.actions[kPickUp].status, ActionStatus::kFailure);
  EXPECT_EQ(r.actions[kMoveToLoc].status, ActionStatus::kSuccess) << "the base still drives to dest";
}

}  // namespace
}  // namespace faultline::sim
