#pragma once
/// @file
/// The observer-based monitor of the plan executor (DESIGN.md section 3): the
/// executor's world model (where it believes each object is, what it holds) and each
/// action's expected effects checked against perceived predicates. It sees only what
/// the robot sees: predicates, the believed base pose and the camera's known mount;
/// never the simulator's ground truth.
///
/// Expected effects (positions in the believed world frame):
///  - move-to-obj(o): object(o) perceived ahead of the base, within the arm's grasp range;
///  - pick-up(o), unstack(o, b): holding(o) from the pressure pads;
///  - move-to-loc(l): the base at l and, if carrying, still holding the object;
///  - put-down(o): handempty, object(o) onground within place_tolerance of the spot
///    in front of the base where it was set down (sim::ManipulationParams::reach_m ahead);
///  - stack(o, b): handempty, object(o) not onground, above where b is believed.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "faultline/isolation/observation.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/world_config.h"

namespace faultline::testbed {

struct MonitorParams {
  /// Planar distance from the base to an object the arm can grasp [m]: the controllers'
  /// 0.55 m pre-grasp reach with a margin for navigation and perception error.
  double reach_min_m = 0.35;
  double reach_max_m = 0.80;
  /// ... and within this of the base's forward axis [m]: the arm grasps what is ahead.
  double reach_lateral_m = 0.10;
  double place_tolerance_m = 0.08;
  /// A stacked object's centre within this of its base's [m]: less than the 5 cm block width
  /// (an offset of a full width would not stand), more than stacking plus perception error.
  double stack_tolerance_m = 0.04;
  double at_location_m = 0.10;
  double at_location_rad = 0.20;
  /// A detection within this of the task's object pose re-anchors it at the first look [m].
  double anchor_gate_m = 0.10;
  /// An expected object is visible when its centre projects at least this far inside
  /// the image [px] and lies beyond min_depth_m in front of the camera.
  double visible_margin_px = 24.0;
  double min_depth_m = 0.25;
};

/// Throws std::invalid_argument naming the field: every distance and angle finite and > 0
/// (the visibility margin >= 0), reach_min_m < reach_max_m.
void ValidateMonitorParams(const MonitorParams& params);

struct Verdict {
  bool success = true;
  std::string reason;  ///< why not (empty on success)
};

class Monitor {
 public:
  Monitor(const sim::Scenario& scenario, const MonitorParams& params);

  /// Initialises the world model from the task's object poses, re-anchored on the
  /// detections of the first look; stores the camera mount and intrinsics.
  void Anchor(const isolation::Observation& first_look, const Eigen::Isometry3d& X_RC,
              const sim::CameraIntrinsics& intrinsics, const sim::CameraParams& camera);
  void BeginAction(int action_index);
  /// The expectation for the isolator at this tick. `robot_depth` is the robot's own
  /// links rendered alone from its camera (the self filter's image, known from the
  /// robot's model and joint encoders): an object behind the arm is not expected to be
  /// seen.
  /// `grasp_closed`: the executor has commanded its fingers closed and their encoders
  /// show them at rest (on an object, or shut on nothing). During pick-up the target
  /// is expected in the hand from then on; during put-down and stack until the fingers
  /// are commanded open. The object put down or stacked is not expected at its old place
  /// while the action runs: moving it is the action's effect, judged at the end.
  isolation::Expectation Expect(const sim::Pose2& base_believed, const sim::CameraFrame& robot_depth,
                                bool close_commanded, bool grasp_closed) const;
  /// The running action's expected effects against `obs` (at the action's end).
  Verdict Judge(const isolation::Observation& obs, const sim::Pose2& base_believed) const;
  /// After a success: the world model takes the action's effects.
  void Commit(const isolation::Observation& obs);

  /// The object the last grasp was commanded on (for the pressure pads), or kNoObject.
  int grasp_object() const { return grasp_; }

 private:
  const isolation::ObjectPercept* Find(const isolation::Observation& obs, int object) const;

  const sim::Scenario& scenario_;
  MonitorParams params_;
  std::vector<isolation::ExpectedObject> map_;
  int holding_ = isolation::kNoObject;  // committed: held after the last success
  int grasp_ = isolation::kNoObject;    // target of the last grasp command
  int action_ = -1;
  Eigen::Isometry3d X_RC_ = Eigen::Isometry3d::Identity();
  sim::CameraIntrinsics intrinsics_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace faultline::testbed
