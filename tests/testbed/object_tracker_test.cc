// The executor's object estimates, the controllers' targets with perception in the loop:
// task pose until perceived, then the detections (a box's yaw from the fits they carry);
// frozen while grasped; carried with the hand at the offset it had when the grip first
// closed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "faultline/testbed/object_tracker.h"

namespace faultline::testbed {
namespace {

using isolation::kNoObject;

sim::Scenario TwoObjects() {
  sim::Scenario s;
  sim::ObjectSpec a;
  a.name = "a";
  a.p_WO = Eigen::Vector3d(1.0, 0.0, 0.025);
  a.yaw_rad = 0.3;
  sim::ObjectSpec b = a;
  b.name = "b";
  b.p_WO = Eigen::Vector3d(0.0, 1.0, 0.025);
  s.world.objects = {a, b};
  return s;
}

isolation::Observation Seen(int object, const Eigen::Vector3d& p_W) {
  isolation::Observation obs;
  isolation::ObjectPercept d;
  d.object = object;
  d.p_W = p_W;
  obs.objects.push_back(d);
  return obs;
}

Eigen::Isometry3d At(const Eigen::Vector3d& p) { return Eigen::Isometry3d(Eigen::Translation3d(p)); }

TEST(ObjectTracker, StartsAtTheTaskPoseUnperceived) {
  const ObjectTracker tracker(TwoObjects());
  const sim::ObjectBelief a = tracker.Belief(0);
  EXPECT_FALSE(a.perceived);
  EXPECT_TRUE(a.X_WO.translation().isApprox(Eigen::Vector3d(1.0, 0.0, 0.025)));
  EXPECT_NEAR(Eigen::AngleAxisd(a.X_WO.linear()).angle(), 0.3, 1e-12);
}

TEST(ObjectTracker, DetectionMovesTheEstimateAndKeepsTheYaw) {
  ObjectTracker tracker(TwoObjects());
  tracker.Update(Seen(0, {1.1, 0.2, 0.025}), At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  const sim::ObjectBelief a = tracker.Belief(0);
  EXPECT_TRUE(a.perceived);
  EXPECT_TRUE(a.X_WO.translation().isApprox(Eigen::Vector3d(1.1, 0.2, 0.025)));
  EXPECT_NEAR(Eigen::AngleAxisd(a.X_WO.linear()).angle(), 0.3, 1e-12);
  EXPECT_FALSE(tracker.Belief(1).perceived) << "b was not seen";
  // Out of view: remembered.
  tracker.Update(isolation::Observation{}, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_TRUE(tracker.Belief(0).X_WO.translation().isApprox(Eigen::Vector3d(1.1, 0.2, 0.025)));
}

TEST(ObjectTracker, StackedObjectRestsOnTheEstimateOfTheOneUnderIt) {
  ObjectTracker tracker(TwoObjects());  // both 5 cm cubes (ObjectSpec's default size)
  tracker.Update(Seen(0, {1.1, 0.2, 0.025}), At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  // b on a, its bottom measured 8 mm high (the edge of a hides its lowest points).
  isolation::Observation obs = Seen(1, {1.105, 0.21, 0.083});
  obs.objects[0].onground = false;
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_TRUE(tracker.Belief(1).X_WO.translation().isApprox(Eigen::Vector3d(1.105, 0.21, 0.075)));
  // The estimate of a covered object lies towards the camera by up to half its width: b
  // still rests on it.
  obs.objects[0].p_W = Eigen::Vector3d(1.124, 0.2, 0.083);
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_DOUBLE_EQ(tracker.Belief(1).X_WO.translation().z(), 0.075);
  // Beside a (footprints apart), nothing is under it: the measured height stands.
  obs.objects[0].p_W = Eigen::Vector3d(1.151, 0.2, 0.083);
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_DOUBLE_EQ(tracker.Belief(1).X_WO.translation().z(), 0.083);
}

TEST(ObjectTracker, GraspedObjectIsNotReplacedByWhatTheHandLeavesInView) {
  ObjectTracker tracker(TwoObjects());
  tracker.Update(Seen(0, {1.1, 0.2, 0.025}), At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  tracker.Update(Seen(0, {1.13, 0.2, 0.025}), At({1.1, 0.2, 0.1}), /*grasping=*/0, kNoObject);
  EXPECT_TRUE(tracker.Belief(0).X_WO.translation().isApprox(Eigen::Vector3d(1.1, 0.2, 0.025)));
}

TEST(ObjectTracker, HeldObjectMovesWithTheHandCentredAndSquaredBetweenThePads) {
  ObjectTracker tracker(TwoObjects());
  tracker.Update(Seen(0, {1.1, 0.2, 0.025}), At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  // A top-down grasp frame (x down, fingers closing along y = world +y), closed 1 cm
  // beside the estimate along the closing axis and 3 cm above its centre.
  Eigen::Isometry3d X_WG_closed = At({1.1, 0.21, 0.055});
  X_WG_closed.linear() << 0, 0, 1,  //
      0, 1, 0,                      //
      -1, 0, 0;
  tracker.Update(isolation::Observation{}, X_WG_closed, 0, 0);
  // The linkage centres the box between the pads (y = 0.21, the hand's) and squares its
  // 0.3 rad yaw with them (0, the nearest quarter turn of the 90 degree closing yaw).
  const Eigen::Isometry3d X_WO_held = At({1.1, 0.21, 0.025});
  EXPECT_TRUE(tracker.Belief(0).X_WO.isApprox(X_WO_held, 1e-12));
  ASSERT_TRUE(tracker.Belief(0).X_GO);
  EXPECT_TRUE(tracker.Belief(0).X_GO->isApprox(X_WG_closed.inverse() * X_WO_held, 1e-12));
  EXPECT_FALSE(tracker.Belief(1).X_GO) << "b is not in the hand";
  const Eigen::Isometry3d X_WG_carry = At({0.5, -0.3, 0.6}) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                                       Eigen::Isometry3d(X_WG_closed.linear());
  // A detection of the held object (say, of the hand in view) does not move it.
  tracker.Update(Seen(0, {2.0, 2.0, 0.0}), X_WG_carry, 0, 0);
  const Eigen::Isometry3d X_WO_carried = X_WG_carry * X_WG_closed.inverse() * X_WO_held;
  EXPECT_TRUE(tracker.Belief(0).X_WO.isApprox(X_WO_carried, 1e-12));
  EXPECT_NEAR(X_WO_carried.linear()(2, 2), 1.0, 1e-12) << "still upright";
  // Released: stays where the hand left it until seen again.
  tracker.Update(isolation::Observation{}, At({0.0, 0.0, 1.0}), 0, kNoObject);
  EXPECT_TRUE(tracker.Belief(0).X_WO.isApprox(X_WO_carried, 1e-12));
  EXPECT_FALSE(tracker.Belief(0).X_GO);
  tracker.Update(Seen(0, {0.7, -0.3, 0.025}), At({0.0, 0.0, 1.0}), kNoObject, kNoObject);
  EXPECT_TRUE(tracker.Belief(0).X_WO.translation().isApprox(Eigen::Vector3d(0.7, -0.3, 0.025)));
}

TEST(ObjectTracker, GraspPoseIsTakenOncePerGraspThoughTheHoldingFlickers) {
  ObjectTracker tracker(TwoObjects());
  tracker.Update(Seen(0, {1.1, 0.2, 0.025}), At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  Eigen::Isometry3d X_WG_closed = At({1.1, 0.2, 0.055});
  X_WG_closed.linear() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  tracker.Update(isolation::Observation{}, X_WG_closed, 0, 0);
  const Eigen::Isometry3d X_GO = *tracker.Belief(0).X_GO;
  // The lift: the fingers jiggle, `holding` drops for a tick while the hand rises 3 cm.
  const Eigen::Isometry3d X_WG_up = At({0.0, 0.0, 0.03}) * X_WG_closed;
  tracker.Update(isolation::Observation{}, X_WG_up, 0, kNoObject);
  const Eigen::Isometry3d X_WG_higher = At({0.0, 0.0, 0.06}) * X_WG_closed;
  tracker.Update(isolation::Observation{}, X_WG_higher, 0, 0);
  ASSERT_TRUE(tracker.Belief(0).X_GO);
  EXPECT_TRUE(tracker.Belief(0).X_GO->isApprox(X_GO, 1e-12)) << "not re-taken from a stale estimate";
  EXPECT_TRUE(tracker.Belief(0).X_WO.isApprox(X_WG_higher * X_GO, 1e-12));
  // A new grasp (the last one ended: grasping none) takes a new one.
  tracker.Update(isolation::Observation{}, X_WG_higher, kNoObject, kNoObject);
  tracker.Update(isolation::Observation{}, At({0.0, 0.0, 1.0}) * X_WG_closed, 0, 0);
  EXPECT_FALSE(tracker.Belief(0).X_GO->isApprox(X_GO, 1e-6));
}

TEST(ObjectTracker, BoxYawIsTheCircularMeanOfTheFitsNearestTheTaskYaw) {
  ObjectTracker tracker(TwoObjects());  // a's task yaw is 0.3 rad
  isolation::Observation obs = Seen(0, {1.0, 0.0, 0.025});
  auto yaw = [&] {
    const Eigen::Vector3d x = tracker.Belief(0).X_WO.linear().col(0);
    return std::atan2(x.y(), x.x());
  };
  // Fits are modulo a quarter turn: 0.35 - pi/2 is the same box yaw as 0.35.
  obs.objects[0].yaw_rad = 0.35 - std::numbers::pi / 2.0;
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_NEAR(yaw(), 0.35, 1e-9) << "resolved to the quarter turn nearest the task's 0.3";
  // Fits either side of the wrap at +-pi/4 average across it, not to 0.
  obs.objects[0].yaw_rad = 0.35;
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  obs.objects[0].yaw_rad = 0.25;
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  // Weights kYawMemory^k, newest first: 0.64 and 0.8 on the two fits at 0.35, 1 on 0.25.
  const double mean = std::atan2((0.64 + 0.8) * std::sin(4 * 0.35) + std::sin(4 * 0.25),
                                 (0.64 + 0.8) * std::cos(4 * 0.35) + std::cos(4 * 0.25)) / 4.0;
  EXPECT_NEAR(yaw(), mean, 1e-9);
  // Fits that disagree (a box seen edge-on, say) leave the estimate as it was.
  const double before = yaw();
  obs.objects[0].yaw_rad = 0.35 + std::numbers::pi / 8.0;
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_NEAR(yaw(), before, 1e-12);
  // A detection without a fit moves the position and keeps the yaw.
  obs.objects[0].yaw_rad.reset();
  obs.objects[0].p_W = Eigen::Vector3d(1.05, 0.0, 0.025);
  tracker.Update(obs, At({0.3, 0.0, 0.5}), kNoObject, kNoObject);
  EXPECT_NEAR(yaw(), before, 1e-12);
}

}  // namespace
}  // namespace faultline::testbed
