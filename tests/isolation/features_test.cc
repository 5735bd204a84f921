// features_i: one case per symbol of every alphabet, from hand-built predicates.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "faultline/isolation/features.h"

namespace faultline::isolation {
namespace {

const FeatureParams kParams;  // 5 cm tolerance, 4 cm shift agreement, 2 N grip

Expectation TwoObjects() {
  Expectation e;
  e.objects.push_back({0, Eigen::Vector3d(1.0, 0.0, 0.025), true, true});
  e.objects.push_back({1, Eigen::Vector3d(1.0, 0.5, 0.025), true, true});
  return e;
}

ObjectPercept Seen(int object, double x, double y, double score = 0.9) {
  ObjectPercept p;
  p.object = object;
  p.p_W = Eigen::Vector3d(x, y, 0.025);
  p.score = score;
  return p;
}

TEST(VisionFeature, EverySymbol) {
  Expectation e = TwoObjects();
  Observation o;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  o.segments.push_back({Eigen::Vector3d(1.01, 0.0, 0.025), Eigen::Vector3d::Constant(0.05), 200, {}, {}});
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  o.segments.clear();
  o.objects.push_back(Seen(1, 1.0, 0.02));  // object 1 detected where 0 should be
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  o.objects = {Seen(0, 1.03, 0.0)};  // 3 cm off: within the 5 cm tolerance
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  o.objects = {Seen(0, 1.3, 0.0)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDisplaced);
  // The best-scoring detection of the object decides.
  o.objects = {Seen(0, 1.3, 0.0, 0.4), Seen(0, 1.0, 0.0, 0.95)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  e.objects[0].visible = false;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnobserved);
  e.objects[0].visible = true;
  e.holding = 0;  // a held object is not judged by the camera
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnobserved);
  EXPECT_EQ(VisionFeature(5, o, e, kParams), kVisionUnobserved);  // not expected at all
}

// A segment shaped like o anywhere in view is o unrecognised (a colour fault keeps the shape),
// unless another object it is shaped like, expected in view and not detected, is nearer.
TEST(VisionFeature, SegmentShapedLikeTheObjectAnywhereInView) {
  Expectation e = TwoObjects();  // object 0 at (1, 0), object 1 at (1, 0.5)
  Observation o;
  const SegmentPercept far{Eigen::Vector3d(1.4, -0.3, 0.025), Eigen::Vector3d::Constant(0.05), 200, {0}, {}};
  o.segments = {far};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);  // 0.5 m from where 0 should be
  o.segments[0].shaped_like.clear();  // the same segment with another shape: nothing of 0 in view
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  // Shaped like both objects, both missing: it is the nearer one's.
  const SegmentPercept near1{Eigen::Vector3d(1.1, 0.45, 0.025), Eigen::Vector3d::Constant(0.05), 200, {0, 1}, {}};
  o.segments = {near1};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  EXPECT_EQ(VisionFeature(1, o, e, kParams), kVisionUnrecognised);
  // Object 1 detected elsewhere, or not expected in view: it no longer claims the segment.
  o.objects = {Seen(1, 1.0, 0.8)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  o.objects.clear();
  e.objects[1].visible = false;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  // A detection of o itself decides first; External still reads a missing o as gone.
  e.objects[1].visible = true;
  o.segments = {far};
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalGone);
  o.objects = {Seen(0, 1.0, 0.0), Seen(1, 1.0, 0.5)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
}

// The object the diagnostic look presents in the hand: the pads cut its outline, so a
// segment there of its colour is o seen, one of another colour o unrecognised, nothing there
// o missing; once the pads lose it, nothing is judged. The markers' frame does not move it
// (it moves with the robot), and it is no reference for the world's models.
TEST(VisionFeature, AnObjectPresentedInTheHandIsJudgedByItsColourThere) {
  Expectation e = TwoObjects();
  const Eigen::Vector3d hand(0.6, 0.3, 0.5);
  e.objects[0].p_W = hand;
  e.objects[0].onground = false;
  e.holding = 0;
  e.presented = 0;
  Observation o;
  o.handempty = false;
  o.holding = 0;
  o.objects = {Seen(1, 1.0, 0.5)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  // Part of it between the pads (2 cm in front of its centre), of its colour, of another's.
  const SegmentPercept part{hand + Eigen::Vector3d(-0.02, 0.0, 0.0), Eigen::Vector3d(0.01, 0.02, 0.03), 40, {}, {0}};
  o.segments = {part};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  o.segments[0].coloured_like = {1};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  // Of its colour but elsewhere: not what is in the hand.
  o.segments = {part};
  o.segments[0].p_W = hand + Eigen::Vector3d(0.0, 0.2, 0.0);
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  // The template matched there after all.
  o.segments.clear();
  o.objects.push_back(ObjectPercept{0, hand, 0.8, true, false, std::nullopt});
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  // Markers that fix a motion do not move the hand's object.
  e.markers = {{0, Eigen::Vector3d(2.5, 1.0, 0.0), true}, {1, Eigen::Vector3d(2.0, -1.0, 0.0), true}};
  o.markers = {{0, Eigen::Vector3d(2.7, 1.0, 0.0)}, {1, Eigen::Vector3d(2.2, -1.0, 0.0)}};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  o.markers.clear();
  // It is no reference of the world: External and Localization see object 1 alone.
  o.objects[1].p_W = hand + Eigen::Vector3d(0.3, 0.0, 0.0);  // even if it read 30 cm off
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAsExpected);
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationConsistent);
  o.objects[1].p_W = hand;
  // The pads lost it, or its place is out of view (behind the arm): nothing judged.
  o.holding = kNoObject;
  o.handempty = true;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnobserved);
  o.holding = 0;
  o.handempty = false;
  e.objects[0].visible = false;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnobserved);
  // Held and not presented (carried): the camera is not judged on it.
  e.objects[0].visible = true;
  e.presented = kNoObject;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnobserved);
}

// The object the pads lost (Expectation::dropped), looked for on the floor where it lands: it
// may have bounced or tumbled, so within drop_radius_m (planar) of there, and by colour as
// well as by template. The markers' frame does not move it (it is placed relative to the
// robot), and it is no reference for the world's models.
TEST(VisionFeature, ADroppedObjectIsLookedForWithinTheDropRadiusOfWhereItLands) {
  Expectation e = TwoObjects();
  const Eigen::Vector3d landing(0.5, -0.3, 0.025);  // object 1 is 0.9 m away
  e.objects[0].p_W = landing;
  e.holding = 0;  // still believed in the hand (a failed move-to-loc committed nothing)
  e.dropped = 0;
  Observation o;
  o.objects = {Seen(1, 1.0, 0.5)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  // Rested 20 cm on (within the radius, far beyond position_tolerance_m), detected there.
  const Eigen::Vector3d rest = landing + Eigen::Vector3d(0.2, 0.0, 0.0);
  o.objects.push_back(ObjectPercept{0, rest, 0.8, true, false, std::nullopt});
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  // Beyond the radius: not what fell.
  o.objects[1].p_W = landing + Eigen::Vector3d(0.0, std::nextafter(kParams.drop_radius_m, 1.0), 0.0);
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  // Tumbled, the template refused it: a segment there of its colour is o, of another colour
  // (painted by a degrade fault) or another object there is something else.
  o.objects.pop_back();
  o.segments = {SegmentPercept{rest, Eigen::Vector3d(0.05, 0.06, 0.05), 150, {0}, {0}}};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  o.segments[0].coloured_like.clear();
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  o.segments.clear();
  o.objects.push_back(ObjectPercept{1, rest, 0.8, true, false, std::nullopt});  // misidentified
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  o.objects = {Seen(1, 1.0, 0.5), ObjectPercept{0, rest, 0.8, true, false, std::nullopt}};
  // Markers that fix a motion do not move it.
  e.markers = {{0, Eigen::Vector3d(2.5, 1.0, 0.0), true}, {1, Eigen::Vector3d(2.0, -1.0, 0.0), true}};
  o.markers = {{0, Eigen::Vector3d(2.7, 1.0, 0.0)}, {1, Eigen::Vector3d(2.2, -1.0, 0.0)}};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  o.markers.clear();
  e.markers.clear();
  // It is no reference of the world, even read 20 cm from where it lands.
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAsExpected);
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationConsistent);
  // Where it lands out of view: nothing judged.
  e.objects[0].visible = false;
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnobserved);
}

TEST(GripperFeature, EverySymbol) {
  Expectation e;
  Observation o;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperIdle);
  e.holding = 0;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperEmpty);  // handempty
  o.handempty = false;
  o.holding = 1;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperEmpty);  // the wrong object
  o.holding = 0;
  o.grip_force_N = 8.0;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperHolding);
  o.grip_force_N = 1.0;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperWeak);
}

// The grip against the grasp's command: with the commanded force known, the pads are weak
// below min_grip_fraction of it (the bound itself holds), whatever the absolute 2 N says;
// without it, the absolute bound decides.
TEST(GripperFeature, AGripIsWeakAgainstTheCommandedForce) {
  Expectation e;
  e.holding = 0;
  e.grip_force_N = 30.0;
  Observation o;
  o.handempty = false;
  o.holding = 0;
  o.grip_force_N = 8.0;  // above 2 N, below half of 30 N
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperWeak);
  o.grip_force_N = kParams.min_grip_fraction * 30.0;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperHolding);
  o.grip_force_N = std::nextafter(kParams.min_grip_fraction * 30.0, 0.0);
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperWeak);
  e.grip_force_N.reset();
  o.grip_force_N = 8.0;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperHolding);
}

// An empty hand where o should be: the encoders say whether the fingers met nothing.
TEST(GripperFeature, AnEmptyHandIsClosedEmptyOnlyWhenTheEncodersSayTheFingersClosedShut) {
  Expectation e;
  e.holding = 0;
  Observation o;  // handempty
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperEmpty);  // no encoders reported
  o.finger_gap_m = 0.0;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperClosedEmpty);
  o.finger_gap_m = std::nextafter(kParams.closed_gap_m, 0.0);
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperClosedEmpty);
  o.finger_gap_m = kParams.closed_gap_m;  // the bound itself is not closed
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperEmpty);
  o.finger_gap_m = 0.1;  // stayed open (no_close) or let go at the object's width (drop)
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperEmpty);
  o.finger_gap_m = 0.0;
  o.handempty = false;
  o.holding = 1;  // holding another object: not closed on nothing
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperEmpty);
  e.holding = kNoObject;  // nothing expected in the hand: no evidence, whatever the fingers
  o.handempty = true;
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperIdle);
}

// Nothing expected in the hand: the encoders against the opening the fingers hold. Fingers
// that leave it by more than finger_hold_tolerance_m have lost their motor's force (no_close,
// drop before the grasp); without a held opening, or without encoders, there is no evidence.
TEST(GripperFeature, OpenFingersOffTheirHeldOpeningAreOffCommand) {
  FeatureParams p = kParams;
  p.finger_hold_tolerance_m = 0x1p-5;  // 3.1 cm; with the opening below, both sides of the
  const double held_m = 0x1p-4;        // bound are exact in binary
  Expectation e;  // nothing expected in the hand
  Observation o;  // handempty
  o.finger_gap_m = 0.0;
  EXPECT_EQ(GripperFeature(o, e, p), kGripperIdle);  // no opening held (closing, or none yet)
  e.finger_gap_m = held_m;
  EXPECT_EQ(GripperFeature(o, e, p), kGripperOffCommand);  // collapsed shut
  o.finger_gap_m = held_m + p.finger_hold_tolerance_m;  // the bound itself is still where held
  EXPECT_EQ(GripperFeature(o, e, p), kGripperIdle);
  o.finger_gap_m = std::nextafter(held_m + p.finger_hold_tolerance_m, 1.0);
  EXPECT_EQ(GripperFeature(o, e, p), kGripperOffCommand);
  o.finger_gap_m = held_m - p.finger_hold_tolerance_m;
  EXPECT_EQ(GripperFeature(o, e, p), kGripperIdle);
  o.finger_gap_m = held_m + 2.0 * p.finger_hold_tolerance_m;  // pushed wider
  EXPECT_EQ(GripperFeature(o, e, p), kGripperOffCommand);
  o.finger_gap_m = held_m - 0.01;  // the drift of a held opening while the arm moves
  EXPECT_EQ(GripperFeature(o, e, kParams), kGripperIdle);
  o.finger_gap_m.reset();  // no encoders reported
  EXPECT_EQ(GripperFeature(o, e, p), kGripperIdle);
  o.finger_gap_m = 0.0;
  e.holding = 0;  // something expected in the hand: the pads and encoders judge it as before
  EXPECT_EQ(GripperFeature(o, e, p), kGripperClosedEmpty);
  EXPECT_EQ(SymbolName(FailureType::kGripper, kGripperOffCommand), "off_command");
}

TEST(LocalizationFeature, EverySymbol) {
  const Expectation e = TwoObjects();
  Observation o;
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationNoReference);
  o.objects = {Seen(0, 1.0, 0.01), Seen(1, 1.01, 0.5)};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationConsistent);
  o.objects = {Seen(0, 1.12, -0.15), Seen(1, 1.13, 0.36)};  // both shifted by ~(0.12, -0.15)
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationCommonShift);
  o.objects = {Seen(0, 1.12, -0.15), Seen(1, 1.0, 0.5)};  // one shifted, one in place
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationPartialShift);
  o.objects = {Seen(0, 1.2, 0.0), Seen(1, 1.0, 0.3)};  // both off, in different directions
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationPartialShift);
  o.objects = {Seen(0, 1.2, 0.0)};  // the only detected object is off
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationCommonShift);
}

TEST(ExternalFeature, EverySymbol) {
  Expectation e = TwoObjects();
  Observation o;
  o.objects = {Seen(0, 1.0, 0.0), Seen(1, 1.0, 0.5)};
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAsExpected);
  o.objects = {Seen(0, 1.4, 0.3), Seen(1, 1.0, 0.5)};
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalDisplaced);
  o.objects = {Seen(0, 1.0, 0.0), Seen(1, 1.0, 0.5)};
  o.objects[1].onground = false;  // toppled or lifted where it should rest on the ground
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalDisplaced);
  o.objects = {Seen(1, 1.0, 0.5)};
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalGone);
  // Present but unrecognised is Vision's business, not an external event.
  o.segments.push_back({Eigen::Vector3d(1.0, 0.0, 0.025), Eigen::Vector3d::Constant(0.05), 200, {}, {}});
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAsExpected);
  o.segments.clear();
  o.objects = {Seen(0, 1.12, -0.15), Seen(1, 1.13, 0.36)};
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAllShifted);
  for (auto& x : e.objects) x.visible = false;
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalNoReference);
}

// The map's markers are references beside the objects: a marker where the map has it says
// the pose is right even when an object moved (external), and with no object in view.
TEST(LocalizationFeature, MarkersAreReferences) {
  Expectation e = TwoObjects();
  e.markers = {{0, Eigen::Vector3d(2.0, 1.0, 0.0), true}, {1, Eigen::Vector3d(2.0, -1.0, 0.0), false}};
  Observation o;
  o.markers = {{0, Eigen::Vector3d(2.01, 1.0, 0.001)}};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationConsistent) << "only a marker seen";
  o.objects = {Seen(0, 1.2, 0.0), Seen(1, 1.0, 0.5)};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationPartialShift) << "one object moved, the marker not";
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalDisplaced);
  o.objects = {Seen(0, 1.2, 0.0)};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationPartialShift)
      << "without the marker this would be a common shift of the one object seen";
  o.objects = {Seen(0, 1.2, 0.0), Seen(1, 1.2, 0.5)};
  o.markers = {{0, Eigen::Vector3d(2.2, 1.0, 0.001)}};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationCommonShift);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAllShifted);
  // A marker seen but not expected in view (marker 1 is not) is no reference.
  o.objects.clear();
  o.markers = {{1, Eigen::Vector3d(2.5, -1.0, 0.001)}};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationNoReference);
}

// A localization error turns the perceived world as well as shifting it: the references then
// move by different offsets, one rigid motion of the plane for all of them. A move of one
// object that keeps no such motion is not a common shift.
TEST(LocalizationFeature, ATurnOfTheWholeWorldIsACommonShift) {
  Expectation e = TwoObjects();
  e.markers = {{0, Eigen::Vector3d(2.5, 1.0, 0.0), true}};
  // The three references turned by 10 degrees about the robot at the origin, then shifted by
  // (0.05, -0.03): offsets from 0.08 m to 0.45 m, far apart, but one motion.
  const Eigen::Rotation2Dd R(10.0 * std::numbers::pi / 180.0);
  auto moved = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = R * p.head<2>() + Eigen::Vector2d(0.05, -0.03);
    return Eigen::Vector3d(q.x(), q.y(), p.z());
  };
  Observation o;
  o.objects = {Seen(0, moved(e.objects[0].p_W).x(), moved(e.objects[0].p_W).y()),
               Seen(1, moved(e.objects[1].p_W).x(), moved(e.objects[1].p_W).y())};
  o.markers = {{0, moved(e.markers[0].p_W)}};
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationCommonShift);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAllShifted);
  // The same offsets, but object 1 also pushed 20 cm along x: no rigid motion explains it.
  o.objects[1].p_W.x() += 0.2;
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationPartialShift);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalDisplaced);
  // Within shift_agreement_m of the rigid motion still agrees (3 cm off it, 4 cm allowed).
  o.objects[1].p_W.x() -= 0.2 - 0.03;
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationCommonShift);
}

// Under a localization error the markers show the perceived world's rigid motion; Vision(o)
// and ExternalEvent then expect each object where that motion puts it (markers_frame), so the
// error alone leaves them with nothing to report, and what it does not explain stands out.
TEST(VisionAndExternalFeatures, AreJudgedWhereTheMarkersPutEachObject) {
  Expectation e = TwoObjects();
  e.markers = {{0, Eigen::Vector3d(2.5, 1.0, 0.0), true}, {1, Eigen::Vector3d(2.0, -1.0, 0.0), true}};
  const Eigen::Rotation2Dd R(8.0 * std::numbers::pi / 180.0);  // turned about the robot, then shifted
  auto moved = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = R * p.head<2>() + Eigen::Vector2d(0.12, -0.05);
    return Eigen::Vector3d(q.x(), q.y(), p.z());
  };
  const Eigen::Vector3d seen0 = moved(e.objects[0].p_W), seen1 = moved(e.objects[1].p_W);
  Observation o;
  o.markers = {{0, moved(e.markers[0].p_W)}, {1, moved(e.markers[1].p_W)}};
  o.objects = {Seen(0, seen0.x(), seen0.y()), Seen(1, seen1.x(), seen1.y())};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAsExpected);
  EXPECT_EQ(LocalizationFeature(o, e, kParams), kLocalizationCommonShift);  // the pose still reads wrong
  FeatureParams believed = kParams;
  believed.markers_frame = false;
  EXPECT_EQ(VisionFeature(0, o, e, believed), kVisionDisplaced);
  EXPECT_EQ(ExternalFeature(o, e, believed), kExternalAllShifted);
  // Object 0 gone from where the markers put it (and from where it is believed).
  o.objects = {Seen(1, seen1.x(), seen1.y())};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionMissing);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalGone);
  // Present there but not recognised: Vision's business.
  o.segments.push_back({seen0, Eigen::Vector3d::Constant(0.05), 200, {}, {}});
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionUnrecognised);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalAsExpected);
  o.segments.clear();
  // Seen where it is believed while the markers moved: it did not move with the world.
  o.objects = {Seen(0, 1.0, 0.0), Seen(1, seen1.x(), seen1.y())};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDisplaced);
  EXPECT_EQ(ExternalFeature(o, e, kParams), kExternalDisplaced);
  // One marker fixes no turn, and markers that disagree fix no motion: the believed places.
  o.objects = {Seen(0, seen0.x(), seen0.y()), Seen(1, seen1.x(), seen1.y())};
  o.markers.pop_back();
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDisplaced);
  o.markers.push_back({1, moved(e.markers[1].p_W) + Eigen::Vector3d(0.2, 0.0, 0.0)});
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDisplaced);
  // Markers where the map has them (within the tolerance) leave the believed places.
  o.markers = {{0, e.markers[0].p_W}, {1, e.markers[1].p_W + Eigen::Vector3d(0.02, 0.0, 0.0)}};
  o.objects = {Seen(0, 1.0, 0.0)};
  EXPECT_EQ(VisionFeature(0, o, e, kParams), kVisionDetected);
}

TEST(FeatureNames, RoundTripForEveryTypeAndSymbol) {
  for (FailureType t : kAllFailureTypes) {
    EXPECT_EQ(ParseFailureType(FailureTypeKey(t)), t);
    for (int s = 0; s < NumSymbols(t); ++s) EXPECT_EQ(ParseSymbol(t, SymbolName(t, s)), s);
    EXPECT_FALSE(ParseSymbol(t, "no-such-symbol").has_value());
  }
  EXPECT_FALSE(ParseFailureType("weather").has_value());
}

}  // namespace
}  // namespace faultline::isolation
