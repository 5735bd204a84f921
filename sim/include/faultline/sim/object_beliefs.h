#pragma once
/// @file
/// Where the robot's executor believes the objects are: the only source of the action
/// controllers' targets (sim/src/controllers.h). The testbed implements it from the
/// robot's perception and world model (closed loop); without one, an Episode runs its
/// controllers on the oracle, World::BelievedX_WO (the true objects seen through the
/// believed base pose), which is what a robot with perfect perception would believe.

#include <optional>

#include <Eigen/Geometry>

namespace faultline::sim {

struct ObjectBelief {
  /// In the believed world frame (the frame of World::base_pose()).
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  /// Whether perception ever placed it. Driving to an object needs only a belief (the
  /// task's pose, say); touching it (grasp, stack on it) needs it perceived, or the
  /// action fails with that reason, as on a real robot.
  bool perceived = false;
  /// While the robot believes it holds the object: its pose in the grasp frame. The
  /// controllers then place it from the hand as it is now (the arm's encoders on the
  /// believed base), not from X_WO, which is as of the last perception tick.
  std::optional<Eigen::Isometry3d> X_GO;
};

class ObjectBeliefs {
 public:
  virtual ~ObjectBeliefs() = default;
  virtual ObjectBelief Belief(int index) const = 0;
};

}  // namespace faultline::sim
