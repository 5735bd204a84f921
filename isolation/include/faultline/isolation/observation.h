#pragma once
/// @file
/// What the isolator reads each perception tick: the paper's symbolic predicates
/// (object, segment, clear, onground, handempty, holding) with positions, and the
/// executor's expectation of the world at that tick. Perception produces
/// Observation; the plan executor (or a recorded trace) produces Expectation.
/// Both are plain data so the isolator runs unchanged on a real robot.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace faultline::isolation {

/// Object identifiers index the episode's object list (0..num_objects-1).
inline constexpr int kNoObject = -1;

/// object(o) with its position, plus clear(o) and onground(o).
struct ObjectPercept {
  int object = kNoObject;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< centroid, believed world frame [m]
  double score = 0.0;      ///< detector match score in [0, 1]
  bool clear = true;       ///< nothing is on top of it
  bool onground = true;    ///< it rests on the ground plane (not on another object)
  /// A box's yaw modulo a quarter turn, in [-pi/4, pi/4), believed world frame, when the
  /// footprint fit was decisive; unset for round objects and unclear views. [rad]
  std::optional<double> yaw_rad;
};

/// segment(s): a point cluster that matched no object template.
struct SegmentPercept {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();       ///< centroid, believed world frame [m]
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  ///< axis-aligned size [m]
  int num_points = 0;
  /// The objects whose shape the segment's geometry fits (its height, and a footprint no
  /// larger than the object's turned any way), for the perception to say that something
  /// shaped like o is there though it does not look like o: a colour fault keeps the shape.
  std::vector<int> shaped_like;
  /// The objects whose colour the segment's mean chromaticity agrees with (the agreement the
  /// detection applies before appearance), for an object seen in part, whose outline says
  /// nothing: one in the hand, between the pads (Expectation::presented).
  std::vector<int> coloured_like;
};

/// A reference marker of the robot's map seen whole on the floor: which one and where its
/// centre is in the believed world frame. Against the map's position it says where the robot
/// is (no predicate of the paper's: the isolator's localization and external-event symbols
/// take markers as references beside the objects).
struct MarkerPercept {
  int marker = -1;  ///< index into the map's markers
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< centre, believed world frame [m]
};

/// One tick of predicates.
struct Observation {
  double time_s = 0.0;
  std::vector<ObjectPercept> objects;
  std::vector<SegmentPercept> segments;
  std::vector<MarkerPercept> markers;
  bool handempty = true;
  int holding = kNoObject;    ///< holding(o), from the gripper pressure pads
  double grip_force_N = 0.0;  ///< summed normal force on both finger pads [N]
  /// Distance between the finger pads, from the finger joints' encoders [m]; nullopt when
  /// not reported (a trace without it).
  std::optional<double> finger_gap_m;
};

/// Where the executor believes an object is, and whether the camera should see it.
struct ExpectedObject {
  int object = kNoObject;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< believed world frame [m]
  bool visible = true;   ///< inside the camera frustum and not occluded by the robot
  bool onground = true;  ///< expected to rest on the ground (false: on another object or held)
};

/// A reference marker of the robot's map where the executor expects to see it.
struct ExpectedMarker {
  int marker = -1;  ///< index into the map's markers (MarkerPercept::marker)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< its place in the map [m]
  bool visible = true;  ///< wholly inside the camera frustum and not behind the robot's links
};

/// The executor's world model at a tick.
struct Expectation {
  std::vector<ExpectedObject> objects;
  std::vector<ExpectedMarker> markers;  ///< every marker of the map
  int holding = kNoObject;  ///< object that should be in the gripper, or kNoObject
  /// The held object the hand shows the camera (the diagnostic look's present pose), or
  /// kNoObject. Its ExpectedObject is then where the executor believes the hand holds it,
  /// in the believed frame (it moves with the robot: no reference for where the robot is).
  int presented = kNoObject;
  /// The object expected in the hand that the pads lost (it fell) and the diagnostic look
  /// looks for, or kNoObject. Its ExpectedObject is then on the floor where it lands if it
  /// left the hand as the hand last held it, in the believed frame (relative to the robot,
  /// like the presented one: no reference for where the robot is); where it came to rest is
  /// known only to within FeatureParams::drop_radius_m.
  int dropped = kNoObject;
  /// The distance between the finger pads the executor holds them at [m]: set once the
  /// encoders have read it after the command (an open hand), until the next gripper
  /// command; unset while the fingers close or travel, and in a trace without it.
  std::optional<double> finger_gap_m;
  /// The summed pad force the executor's grasp commands while it holds an object [N]; unset
  /// with nothing expected in the hand, and in a trace without it.
  std::optional<double> grip_force_N;
};

}  // namespace faultline::isolation
