// The monitor against hand-built predicates: each action's expected effects, and the
// expectation it hands the isolator (visibility through the camera and past the arm).
#include <gtest/gtest.h>

#include "faultline/testbed/monitor.h"
#include "faultline/testbed/scenario_loader.h"
#include "test_paths.h"

namespace faultline::testbed {
namespace {

using faultline::testing::SourcePath;
using isolation::kNoObject;

// Camera 1 m up, looking along +x, pitched 45 degrees down (optical frame: z forward, x right, y down).
Eigen::Isometry3d CameraMount() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  const Eigen::Matrix3d optical = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  X.linear() = Eigen::AngleAxisd(0.7853981634, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical;
  return X;
}

struct Fixture {
  sim::Scenario scenario = LoadScenario(SourcePath("scenarios/transport.yaml"));
  sim::CameraParams camera{};
  sim::CameraIntrinsics K;
  sim::CameraFrame no_robot;
  Monitor monitor{scenario, MonitorParams{}};
  Fixture() {
    camera = scenario.world.camera;
    K = sim::IntrinsicsFromParams(camera);
    no_robot.width = camera.width;
    no_robot.height = camera.height;
    no_robot.depth_m.assign(static_cast<std::size_t>(camera.width * camera.height), 0.0f);
    monitor.Anchor({}, CameraMount(), K, camera);
  }
};

isolation::Observation Seen(int object, const Eigen::Vector3d& p, bool onground = true) {
  isolation::Observation obs;
  obs.objects.push_back({object, p, 0.9, true, onground});
  return obs;
}

TEST(Monitor, MoveToObjWantsTheObjectAheadWithinGraspRange) {
  Fixture f;
  const sim::Pose2 base{0.65, 0.3, 0.0};  // transport: red_box at (1.2, 0.3)
  f.monitor.BeginAction(0);
  EXPECT_TRUE(f.monitor.Judge(Seen(0, {1.2, 0.3, 0.025}), base).success);
  EXPECT_FALSE(f.monitor.Judge(Seen(0, {1.2, 0.45, 0.025}), base).success) << "15 cm to the side";
  EXPECT_FALSE(f.monitor.Judge(Seen(0, {1.6, 0.3, 0.025}), base).success) << "out of reach";
  const Verdict v = f.monitor.Judge({}, base);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason, "object(red_box) not perceived");
}

TEST(Monitor, PickUpWantsHoldingFromThePads) {
  Fixture f;
  f.monitor.BeginAction(1);
  EXPECT_EQ(f.monitor.grasp_object(), 0) << "the pads learn what is grasped from the command";
  isolation::Observation obs;
  obs.handempty = false;
  obs.holding = 0;
  EXPECT_TRUE(f.monitor.Judge(obs, {}).success);
  EXPECT_FALSE(f.monitor.Judge(isolation::Observation{}, {}).success);
}

TEST(Monitor, PutDownWantsTheObjectOngroundAtTheSpotInFront) {
  Fixture f;
  const sim::Pose2 dest{2.0, -0.5, 0.0};
  f.monitor.BeginAction(3);
  EXPECT_TRUE(f.monitor.Judge(Seen(0, {2.55, -0.5, 0.025}), dest).success);
  EXPECT_FALSE(f.monitor.Judge(Seen(0, {2.75, -0.5, 0.025}), dest).success) << "20 cm off the spot";
  isolation::Observation held = Seen(0, {2.55, -0.5, 0.025});
  held.handempty = false;
  EXPECT_FALSE(f.monitor.Judge(held, dest).success);
}

TEST(Monitor, ExpectationFollowsTheCameraTheArmAndTheHand) {
  Fixture f;
  f.monitor.BeginAction(0);
  // From the origin the box at (1.2, 0.3) is in view; turned around, it is behind.
  EXPECT_TRUE(f.monitor.Expect({0.0, 0.0, 0.0}, f.no_robot, false, false).objects[0].visible);
  EXPECT_FALSE(f.monitor.Expect({0.0, 0.0, 3.14159}, f.no_robot, false, false).objects[0].visible);
  // The robot's own link in front of every pixel hides it.
  sim::CameraFrame arm = f.no_robot;
  arm.depth_m.assign(arm.depth_m.size(), 0.3f);
  EXPECT_FALSE(f.monitor.Expect({0.0, 0.0, 0.0}, arm, false, false).objects[0].visible);
  // During pick-up the box is expected in the hand once the fingers have closed.
  f.monitor.BeginAction(1);
  EXPECT_EQ(f.monitor.Expect({}, f.no_robot, true, false).holding, kNoObject);
  EXPECT_EQ(f.monitor.Expect({}, f.no_robot, true, true).holding, 0);
}

}  // namespace
}  // namespace faultline::testbed
