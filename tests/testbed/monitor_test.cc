// The monitor against hand-built predicates: each action's expected effects, the vote at
// an action's end, the per-tick invariants with their debounce window, and the expectation
// it hands the isolator (visibility through the camera and past the arm).
#include <cmath>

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
  explicit Fixture(const char* path = "scenarios/transport.yaml") : scenario(LoadScenario(SourcePath(path))) { Init(); }
  sim::Scenario scenario;
  sim::CameraParams camera{};
  sim::CameraIntrinsics K;
  sim::SceneRays no_robot;  // nothing to cast against
  sim::SceneRays arm;       // a robot link 0.3 m in front of every pixel (the base at the origin)
  Monitor monitor{scenario, MonitorParams{}};
  void Init() {
    camera = scenario.world.camera;
    K = sim::IntrinsicsFromParams(camera);
    sim::RenderScene link;
    link.primitives.emplace_back();
    link.primitives[0].shape = sim::PrimitiveShape::kPlane;
    link.primitives[0].X_WG = CameraMount() * Eigen::Translation3d(0.0, 0.0, 0.3);
    link.primitives[0].size_m = Eigen::Vector3d(10.0, 10.0, 0.0);
    link.primitives[0].robot_link = true;
    arm.Set(link, CameraMount(), K, camera.near_m, camera.far_m);
    monitor.Anchor({}, CameraMount(), K, camera);
  }
};

isolation::Observation Seen(int object, const Eigen::Vector3d& p, bool onground = true) {
  isolation::Observation obs;
  obs.objects.push_back({object, p, 0.9, true, onground, std::nullopt});
  return obs;
}

// blocks_tower's task poses of red_block (0) and green_block (1).
const Eigen::Vector3d kRed(1.2, 0.0, 0.025), kGreen(1.0, 0.6, 0.025);

// An expectation that red_block and green_block are in view where the task put them.
isolation::Expectation BothInView() {
  isolation::Expectation e;
  e.objects = {{0, kRed, true, true}, {1, kGreen, true, true}};
  return e;
}

// red_block seen at `red`, green_block where the task put it.
isolation::Observation BothSeen(const Eigen::Vector3d& red) {
  isolation::Observation obs = Seen(0, red);
  obs.objects.push_back({1, kGreen, 0.9, true, true, std::nullopt});
  return obs;
}

// transport while carrying red_box (out of view in the hand).
isolation::Expectation Carrying() {
  isolation::Expectation e;
  e.objects = {{0, {1.2, 0.3, 0.025}, false, true}};
  e.holding = 0;
  return e;
}

// Watch over `ticks` ticks of the same predicates, the base at the origin, no robot link in
// view: the tick (1-based) of the first violation, or 0.
int FirstViolation(Fixture* f, const isolation::Observation& obs, const isolation::Expectation& expect, int ticks,
                   std::optional<Violation>* violation, const sim::SceneRays* robot_rays = nullptr,
                   bool close_commanded = false) {
  for (int t = 1; t <= ticks; ++t) {
    *violation = f->monitor.Watch(obs, expect, {}, robot_rays != nullptr ? *robot_rays : f->no_robot, close_commanded);
    if (*violation) return t;
  }
  return 0;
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
  EXPECT_FALSE(f.monitor.Expect({0.0, 0.0, 0.0}, f.arm, false, false).objects[0].visible);
  // During pick-up the box is expected in the hand once the fingers have closed.
  f.monitor.BeginAction(1);
  EXPECT_EQ(f.monitor.Expect({}, f.no_robot, true, false).holding, kNoObject);
  EXPECT_EQ(f.monitor.Expect({}, f.no_robot, true, true).holding, 0);
}

TEST(Monitor, EndVerdictIsTheMajorityOfTheLastFrames) {
  Fixture f;
  const sim::Pose2 base{0.65, 0.3, 0.0};
  const isolation::Observation seen = Seen(0, {1.2, 0.3, 0.025});
  f.monitor.BeginAction(0);
  EXPECT_TRUE(f.monitor.JudgeAtEnd().success) << "nothing remembered";
  // One frame's miss among three does not fail move-to-obj; two do.
  f.monitor.Remember(seen, base);
  f.monitor.Remember({}, base);
  f.monitor.Remember(seen, base);
  EXPECT_TRUE(f.monitor.JudgeAtEnd().success);
  f.monitor.Remember({}, base);  // the first frame drops out: miss, seen, miss
  const Verdict v = f.monitor.JudgeAtEnd();
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason, "object(red_box) not perceived");
  f.monitor.BeginAction(0);  // a new action forgets the frames
  EXPECT_TRUE(f.monitor.JudgeAtEnd().success);
}

TEST(Monitor, DroppedObjectIsAFailureOnlyOnceItPersistsForTheDebounceWindow) {
  Fixture f;
  f.monitor.BeginAction(2);  // move-to-loc(dest), carrying red_box
  const isolation::Observation empty_hand{};
  std::optional<Violation> v;
  EXPECT_EQ(FirstViolation(&f, empty_hand, Carrying(), 5, &v), MonitorParams{}.debounce_ticks);
  EXPECT_EQ(v->check, "held");
  EXPECT_EQ(v->detail, "holding(red_box) expected, the pads read 0.0 N");
  // Two ticks of an empty hand, one of a good grip, two more: never three in a row.
  f.monitor.BeginAction(2);
  isolation::Observation holding;
  holding.handempty = false;
  holding.holding = 0;
  holding.grip_force_N = 30.0;
  const isolation::Observation* ticks[] = {&empty_hand, &empty_hand, &holding, &empty_hand, &empty_hand};
  for (const isolation::Observation* obs : ticks) {
    EXPECT_FALSE(f.monitor.Watch(*obs, Carrying(), {}, f.no_robot, true));
  }
}

TEST(Monitor, GripForceOutsideTheCommandedBandIsAFailure) {
  Fixture f;
  f.monitor.BeginAction(2);
  isolation::Observation obs;
  obs.handempty = false;
  obs.holding = 0;
  obs.grip_force_N = 29.5;  // the grasp commands 2 x 15 N
  std::optional<Violation> v;
  EXPECT_EQ(FirstViolation(&f, obs, Carrying(), 5, &v), 0);
  obs.grip_force_N = 4.0;  // a weak grip that still holds
  EXPECT_EQ(FirstViolation(&f, obs, Carrying(), 5, &v), 3);
  EXPECT_EQ(v->check, "grip");
  EXPECT_EQ(v->detail, "holding(red_box): the pads read 4.0 N, the grasp commanded 30.0 N");
}

TEST(Monitor, ObjectsNotManipulatedMustStayWhereBelievedAndBeSeen) {
  Fixture f("scenarios/blocks_tower.yaml");
  f.monitor.BeginAction(0);  // move-to-obj(green_block): its target is watched too
  std::optional<Violation> v;
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 5, &v), 0);
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed + Eigen::Vector3d(0.0, 0.1, 0.0)), BothInView(), 5, &v), 3);
  EXPECT_EQ(v->check, "still");
  EXPECT_EQ(v->detail, "object(red_block) seen 0.10 m from where it is believed");
  EXPECT_EQ(v->object, 0);  // red_block, not the action's green_block
  // Seen once in the action, then not: a failure. Never seen in it: no evidence either way
  // (perception may never pick out a small far object).
  f.monitor.BeginAction(0);
  EXPECT_EQ(FirstViolation(&f, Seen(1, kGreen), BothInView(), 5, &v), 0);
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 1, &v), 0);
  EXPECT_EQ(FirstViolation(&f, Seen(1, kGreen), BothInView(), 5, &v), 3);
  EXPECT_EQ(v->check, "seen");
  EXPECT_EQ(v->detail, "object(red_block) expected in view, not perceived");
  EXPECT_EQ(v->object, 0);
  // Not expected in view, or with any of its image behind the robot's links: not missed.
  f.monitor.BeginAction(0);
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 1, &v), 0);
  isolation::Expectation red_hidden = BothInView();
  red_hidden.objects[0].visible = false;
  EXPECT_EQ(FirstViolation(&f, Seen(1, kGreen), red_hidden, 5, &v), 0);
  EXPECT_EQ(FirstViolation(&f, Seen(1, kGreen), BothInView(), 5, &v, &f.arm), 0);
  f.monitor.BeginAction(0);
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 2, &v), 0);
  isolation::Observation green_moved = BothSeen(kRed);
  green_moved.objects[1].p_W.x() += 0.2;
  EXPECT_EQ(FirstViolation(&f, green_moved, BothInView(), 5, &v), 3) << "the count restarts with a good tick";
  EXPECT_EQ(v->detail, "object(green_block) seen 0.20 m from where it is believed");
  // During pick-up the other objects are watched as before.
  f.monitor.BeginAction(1);
  EXPECT_EQ(FirstViolation(&f, Seen(0, kRed), BothInView(), 5, &v), 0);
  EXPECT_EQ(FirstViolation(&f, isolation::Observation{}, BothInView(), 5, &v), 3) << "red_block is watched";
}

// A pick-up's target lies where it is believed until the fingers are commanded closed on it:
// moved or gone from view before then is a failure; once they close, the hand moves and
// covers it, and neither counts.
TEST(Monitor, PickUpTargetIsWatchedUntilTheFingersAreCommandedClosed) {
  Fixture f("scenarios/blocks_tower.yaml");
  f.monitor.BeginAction(1);  // pick-up(green_block)
  std::optional<Violation> v;
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 2, &v), 0);
  isolation::Observation green_moved = BothSeen(kRed);
  green_moved.objects[1].p_W.y() += 0.1;
  EXPECT_EQ(FirstViolation(&f, green_moved, BothInView(), 5, &v), 3);
  EXPECT_EQ(v->check, "still");
  EXPECT_EQ(v->detail, "object(green_block) seen 0.10 m from where it is believed");
  f.monitor.BeginAction(1);
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 1, &v), 0);
  EXPECT_EQ(FirstViolation(&f, Seen(0, kRed), BothInView(), 5, &v), 3);
  EXPECT_EQ(v->check, "seen");
  EXPECT_EQ(v->detail, "object(green_block) expected in view, not perceived");
  f.monitor.BeginAction(1);
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed), BothInView(), 1, &v, nullptr, true), 0);
  EXPECT_EQ(FirstViolation(&f, green_moved, BothInView(), 5, &v, nullptr, true), 0) << "closing on it";
  EXPECT_EQ(FirstViolation(&f, Seen(0, kRed), BothInView(), 5, &v, nullptr, true), 0) << "in the closing hand";
}

// A stack's support lies where it is believed until the fingers are commanded open over it:
// moved or gone from view while the object is carried onto it is a failure; once they open,
// the object set on it covers and may shift it, and neither counts.
TEST(Monitor, StackSupportIsWatchedUntilTheFingersAreCommandedOpen) {
  Fixture f("scenarios/blocks_tower.yaml");
  f.monitor.BeginAction(2);  // stack(green_block, red_block)
  isolation::Expectation carrying;
  carrying.objects = {{0, kRed, true, true}, {1, kGreen, false, true}};
  carrying.holding = 1;
  auto holding_green = [](isolation::Observation obs) {
    obs.handempty = false;
    obs.holding = 1;
    obs.grip_force_N = 30.0;  // the grasp's 2 x 15 N
    return obs;
  };
  std::optional<Violation> v;
  EXPECT_EQ(FirstViolation(&f, holding_green(Seen(0, kRed)), carrying, 2, &v, nullptr, true), 0);
  const isolation::Observation red_moved = holding_green(Seen(0, kRed + Eigen::Vector3d(0.0, 0.1, 0.0)));
  EXPECT_EQ(FirstViolation(&f, red_moved, carrying, 5, &v, nullptr, true), 3);
  EXPECT_EQ(v->check, "still");
  EXPECT_EQ(v->detail, "object(red_block) seen 0.10 m from where it is believed");
  f.monitor.BeginAction(2);
  EXPECT_EQ(FirstViolation(&f, holding_green(Seen(0, kRed)), carrying, 1, &v, nullptr, true), 0);
  EXPECT_EQ(FirstViolation(&f, holding_green({}), carrying, 5, &v, nullptr, true), 3);
  EXPECT_EQ(v->check, "seen");
  EXPECT_EQ(v->detail, "object(red_block) expected in view, not perceived");
  f.monitor.BeginAction(2);
  isolation::Expectation released = carrying;
  released.holding = kNoObject;
  EXPECT_EQ(FirstViolation(&f, Seen(0, kRed), released, 1, &v), 0);
  EXPECT_EQ(FirstViolation(&f, Seen(0, kRed + Eigen::Vector3d(0.0, 0.1, 0.0)), released, 5, &v), 0) << "released on it";
  EXPECT_EQ(FirstViolation(&f, isolation::Observation{}, released, 5, &v), 0) << "under the released object";
}

// The look turns to the object the detection named, else to the action's first object.
TEST(Monitor, TheLookTurnsToTheNamedObject) {
  Fixture f("scenarios/blocks_tower.yaml");
  f.monitor.BeginAction(0);  // move-to-obj(green_block), the base at the origin facing +x
  const sim::Pose2 base{0.0, 0.0, 0.0};
  const std::optional<Monitor::Look> own = f.monitor.PlanLook(base);
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->object, 1);
  EXPECT_NEAR(own->yaw_rad, std::atan2(kGreen.y(), kGreen.x()), 1e-12);
  const std::optional<Monitor::Look> named = f.monitor.PlanLook(base, 0);
  ASSERT_TRUE(named.has_value());
  EXPECT_EQ(named->object, 0);
  EXPECT_NEAR(named->yaw_rad, std::atan2(kRed.y(), kRed.x()), 1e-12);
  EXPECT_EQ(f.monitor.PlanLook(base, kNoObject)->object, 1);
}

// The look presents the object the pads held at the last tick when it is the look's own;
// Expect then has it in the hand, where the executor believes the hand holds it, in view
// unless outside the image or behind the robot's links, and nowhere without that belief.
TEST(Monitor, TheLookPresentsTheHeldObjectAndExpectsItInTheHand) {
  Fixture f;  // transport: move-to-obj, pick-up, move-to-loc, put-down of red_box
  f.monitor.BeginAction(1);  // pick-up(red_box)
  isolation::Observation held;
  held.handempty = false;
  held.holding = 0;
  const sim::Pose2 base{0.0, 0.0, 0.0};
  f.monitor.Remember(isolation::Observation{}, base);
  EXPECT_FALSE(f.monitor.PlanLook(base)->present) << "the pads held nothing at the last tick";
  f.monitor.Remember(held, base);
  const std::optional<Monitor::Look> look = f.monitor.PlanLook(base);
  ASSERT_TRUE(look.has_value());
  EXPECT_EQ(look->object, 0);
  EXPECT_TRUE(look->present);
  f.monitor.BeginLook(*look);
  EXPECT_EQ(f.monitor.presented(), 0);
  const Eigen::Vector3d hand(0.45, 0.25, 0.45);  // ahead and to the left, in view
  const isolation::Expectation e = f.monitor.Expect(base, f.no_robot, false, false, hand);
  EXPECT_EQ(e.holding, 0) << "the failed pick-up committed nothing, but the pads hold it";
  EXPECT_EQ(e.presented, 0);
  EXPECT_EQ(e.objects[0].p_W, hand);
  EXPECT_TRUE(e.objects[0].visible);
  EXPECT_FALSE(e.objects[0].onground);
  EXPECT_FALSE(f.monitor.Expect(base, f.arm, false, false, hand).objects[0].visible) << "behind a link";
  EXPECT_FALSE(f.monitor.Expect(base, f.no_robot, false, false).objects[0].visible) << "no belief of the hand";
  // Another object's look (the named one) presents nothing.
  Fixture g("scenarios/blocks_tower.yaml");
  g.monitor.BeginAction(1);  // pick-up(green_block)
  g.monitor.Remember(held, base);  // red_block, object 0, in the pads
  EXPECT_EQ(g.monitor.PlanLook(base)->object, 1);
  EXPECT_FALSE(g.monitor.PlanLook(base)->present);
}

// An object the pads lost (it fell) is looked for where it lands: from where the hand last
// held it, with the hand's velocity, after the free fall from the hand's height to resting on
// the floor. Expect has it there, on the ground; the look faces it and stands where the
// camera's optical axis meets it. Without a last grip of the look's object, or when the pads
// still hold it, nothing fell.
TEST(Monitor, TheLookLooksForADroppedObjectWhereItLands) {
  Fixture f;  // transport: red_box (0), 5 cm high
  f.monitor.BeginAction(1);
  f.monitor.Commit();        // pick-up(red_box) succeeded: held
  f.monitor.BeginAction(2);  // move-to-loc(dest): the look's object is the one in the hand
  const sim::Pose2 base{0.3, 0.1, 0.0};
  f.monitor.Remember(isolation::Observation{}, base);  // the pads read nothing at the last tick
  const Monitor::LastHeld held{0, Eigen::Vector3d(0.48, 0.6, 0.45), Eigen::Vector3d(0.4, -0.2, 0.0), 11.0};
  const std::optional<Monitor::Look> look = f.monitor.PlanLook(base, kNoObject, held);
  ASSERT_TRUE(look.has_value());
  EXPECT_EQ(look->object, 0);
  EXPECT_FALSE(look->present);
  ASSERT_TRUE(look->dropped);
  const double fall_s = std::sqrt(2.0 * (0.45 - 0.025) / 9.81);  // 0.294 s
  const Eigen::Vector3d landing(0.48 + 0.4 * fall_s, 0.6 - 0.2 * fall_s, 0.025);
  EXPECT_TRUE(look->drop_p_W.isApprox(landing, 1e-12)) << look->drop_p_W.transpose();
  EXPECT_NEAR(look->yaw_rad, std::atan2(landing.y() - 0.1, landing.x() - 0.3), 1e-12);
  // The base stands where the camera's optical axis meets the landing point.
  ASSERT_TRUE(look->stand_xy_m.has_value());
  const Eigen::Isometry3d X_WC =
      sim::ToIsometry({look->stand_xy_m->x(), look->stand_xy_m->y(), look->yaw_rad}) * CameraMount();
  const Eigen::Vector3d axis = X_WC.rotation().col(2);
  const Eigen::Vector3d hit = X_WC.translation() + ((landing.z() - X_WC.translation().z()) / axis.z()) * axis;
  EXPECT_TRUE(hit.isApprox(landing, 1e-12)) << hit.transpose();
  EXPECT_FALSE(f.monitor.PlanLook(base)->stand_xy_m.has_value()) << "a look that turns in place";
  f.monitor.BeginLook(*look);
  const isolation::Expectation e = f.monitor.Expect(base, f.no_robot, false, false);
  EXPECT_EQ(e.dropped, 0);
  EXPECT_EQ(e.presented, kNoObject);
  EXPECT_EQ(e.objects[0].p_W, look->drop_p_W);
  EXPECT_TRUE(e.objects[0].onground);
  // Another object's last grip, or none: nothing fell.
  EXPECT_FALSE(f.monitor.PlanLook(base, kNoObject, Monitor::LastHeld{1, held.p_W, held.v_W, held.time_s})->dropped);
  EXPECT_FALSE(f.monitor.PlanLook(base)->dropped);
  // The pads hold it at the last tick: it is presented, not looked for.
  isolation::Observation holding;
  holding.handempty = false;
  holding.holding = 0;
  f.monitor.Remember(holding, base);
  EXPECT_TRUE(f.monitor.PlanLook(base, kNoObject, held)->present);
  EXPECT_FALSE(f.monitor.PlanLook(base, kNoObject, held)->dropped);
}

TEST(Monitor, ObjectFirstSeenLaterIsAnchoredWithinTheGate) {
  Fixture f("scenarios/blocks_tower.yaml");  // the first look saw nothing: nothing is anchored yet
  f.monitor.BeginAction(0);
  std::optional<Violation> v;
  // 4 cm from the task's pose (its jitter, say): anchored there, then still.
  EXPECT_EQ(FirstViolation(&f, BothSeen(kRed + Eigen::Vector3d(0.04, 0.0, 0.0)), BothInView(), 5, &v), 0);
  Fixture g("scenarios/blocks_tower.yaml");
  g.monitor.BeginAction(0);
  // 20 cm from it, beyond the anchor gate: not where the task put it.
  EXPECT_EQ(FirstViolation(&g, BothSeen(kRed + Eigen::Vector3d(0.2, 0.0, 0.0)), BothInView(), 5, &v), 3);
  EXPECT_EQ(v->detail, "object(red_block) seen 0.20 m from where it is believed");
}

TEST(Monitor, ObjectUnderAStackedOneNeedNotBeSeen) {
  Fixture f("scenarios/blocks_tower.yaml");  // red_block (0) at (1.2, 0), green (1), blue (2)
  f.monitor.BeginAction(2);                   // stack(green_block, red_block)
  f.monitor.Remember(Seen(1, {1.2, 0.0, 0.075}, /*onground=*/false), {0.65, 0.0, 0.0});
  ASSERT_TRUE(f.monitor.JudgeAtEnd().success);
  f.monitor.Commit();
  f.monitor.BeginAction(3);  // move-to-obj(blue_block)
  isolation::Expectation e;
  e.objects = {{0, {1.2, 0.0, 0.025}, true, true}, {1, {1.2, 0.0, 0.075}, true, false}};
  std::optional<Violation> v;
  isolation::Observation both = Seen(0, kRed);
  both.objects.push_back({1, {1.2, 0.0, 0.075}, 0.9, true, false, std::nullopt});
  EXPECT_EQ(FirstViolation(&f, both, e, 1, &v), 0);
  EXPECT_EQ(FirstViolation(&f, Seen(1, {1.2, 0.0, 0.075}, false), e, 5, &v), 0) << "red is under green";
  EXPECT_EQ(FirstViolation(&f, Seen(0, {1.2, 0.0, 0.025}), e, 5, &v), 3);
  EXPECT_EQ(v->detail, "object(green_block) expected in view, not perceived");
}

// transport's markers: north at (2.0, 1.0), east at (3.2, -0.1).
isolation::Observation MarkersSeen(const Eigen::Vector2d& shift, bool both = true) {
  isolation::Observation obs;
  obs.markers.push_back({0, Eigen::Vector3d(2.0 + shift.x(), 1.0 + shift.y(), 0.001)});
  if (both) obs.markers.push_back({1, Eigen::Vector3d(3.2 + shift.x(), -0.1 + shift.y(), 0.001)});
  return obs;
}

// The pose check: every marker seen off its map place by more than pose_tolerance_m, for the
// debounce window, stops the action; one marker where the map has it, or none in view, is no
// failure. The check is part of the end verdict too, and names itself there.
TEST(Monitor, MarkersOffTheMapAreAPoseFailure) {
  Fixture f;
  ASSERT_EQ(f.scenario.world.markers.size(), 2u);
  f.monitor.BeginAction(0);
  const isolation::Expectation nothing;
  std::optional<Violation> v;
  EXPECT_EQ(FirstViolation(&f, MarkersSeen({0.02, -0.02}), nothing, 5, &v), 0) << "within the tolerance";
  EXPECT_EQ(FirstViolation(&f, isolation::Observation{}, nothing, 5, &v), 0) << "no marker in view";
  isolation::Observation one_off = MarkersSeen({0.2, 0.0});
  one_off.markers[1].p_W = Eigen::Vector3d(3.2, -0.1, 0.001);
  EXPECT_EQ(FirstViolation(&f, one_off, nothing, 5, &v), 0) << "one marker agrees with the map";
  EXPECT_EQ(FirstViolation(&f, MarkersSeen({0.2, 0.0}), nothing, 5, &v), MonitorParams{}.debounce_ticks);
  EXPECT_EQ(v->check, "pose");
  EXPECT_EQ(v->detail, "every reference marker in view is at least 0.20 m from its place in the map");
  f.monitor.BeginAction(0);
  EXPECT_EQ(FirstViolation(&f, MarkersSeen({0.0, 0.08}, false), nothing, 5, &v), MonitorParams{}.debounce_ticks)
      << "one marker in view, off";
  // At the end of move-to-loc(dest), at dest: the markers contradict it, so the effect's own
  // check (the believed base at dest) does not decide.
  f.monitor.BeginAction(2);
  const sim::Pose2 dest{2.0, -0.5, 0.0};
  isolation::Observation at_dest = MarkersSeen({-0.15, 0.1});
  at_dest.handempty = false;
  at_dest.holding = 0;
  const Verdict end = f.monitor.Judge(at_dest, dest);
  EXPECT_FALSE(end.success);
  EXPECT_EQ(end.check, "pose");
  at_dest.markers = MarkersSeen({0.01, 0.0}).markers;
  EXPECT_TRUE(f.monitor.Judge(at_dest, dest).success);
}

TEST(Monitor, InvariantParamsAreValidated) {
  const sim::Scenario scenario = LoadScenario(SourcePath("scenarios/transport.yaml"));
  auto rejects = [&](auto set, const std::string& field) {
    MonitorParams p;
    set(&p);
    try {
      Monitor m(scenario, p);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rejects([](MonitorParams* p) { p->debounce_ticks = 0; }, "debounce_ticks");
  rejects([](MonitorParams* p) { p->end_vote_frames = 0; }, "end_vote_frames");
  rejects([](MonitorParams* p) { p->moved_tolerance_m = 0.0; }, "moved_tolerance_m");
  rejects([](MonitorParams* p) { p->min_grip_fraction = 1.0; }, "min_grip_fraction");
  rejects([](MonitorParams* p) { p->max_grip_fraction = 1.0; }, "max_grip_fraction");
  rejects([](MonitorParams* p) { p->pose_tolerance_m = -0.1; }, "pose_tolerance_m");
}

}  // namespace
}  // namespace faultline::testbed
