#pragma once
// The physical controller of one plan action (internal to sim). An action is a
// short sequence of phases (drive the base, move the hand along a straight line,
// open or close the gripper, wait), followed by a ground-truth success check.
// Targets come from the robot's believed base pose (odometry) and where it believes the
// objects are: the ObjectBeliefs the episode was given (perception and the world model,
// closed loop), or without one the oracle World::BelievedX_WO (the true objects seen
// from the robot, so an odometry error moves them with the robot, as perception in the
// believed frame would). Hand targets are computed when their phase starts; a drive to an
// object re-aims while it runs when given beliefs. A drive may aim at an object the robot
// has never perceived (where the task says it is); a grasp or a stack on it fails the
// action. The success checks are ground truth: true base pose, true object
// poses. Their tuning is the scenario's navigation, manipulation and success_checks params
// (world_config.h).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "faultline/sim/episode.h"
#include "faultline/sim/object_beliefs.h"
#include "faultline/sim/world.h"
#include "faultline/sim/world_config.h"

namespace faultline::sim {

class ActionController {
 public:
  /// `scenario` (whose params Episode validated) and `beliefs` must outlive the
  /// controller; null `beliefs` is the oracle.
  ActionController(World* world, const Scenario& scenario, const ActionCall& call, const ObjectBeliefs* beliefs);
  /// The diagnostic look (Episode::StartLook): the base brought to rest; unless the arm is
  /// at its home or the hand at the carry pose (both out of the camera's view), the hand up
  /// by the approach height (no higher than the carry pose) and to the carry pose; with
  /// `look.present_held`, up and to the present pose instead (PresentPose), whatever the
  /// arm's pose; the base to the believed heading `look.yaw_rad`, in place or at
  /// `look.stand_xy_m` (coarsely); then still for `look.dwell_s`. It has no success check; it
  /// fails only as any phase can (the time limit of a move, an unreachable hand pose).
  ActionController(World* world, const Scenario& scenario, const LookCommand& look);
  /// Runs the controller for the coming physics step; returns the action's status.
  ActionStatus Tick();
  const std::string& reason() const { return reason_; }

 private:
  enum class PhaseResult { kRunning, kDone, kFailed };
  struct Phase {
    std::string name;
    std::function<void()> start;
    std::function<PhaseResult()> tick;
  };

  // The phases and success check of each action type.
  void PlanMoveToObject(int object);
  void PlanMoveToLocation(const Pose2& target);
  void PlanPickUp(int object);  // pick-up and unstack
  void PlanPutDown(int held);
  void PlanStack(int held, int base);

  /// `track`: re-aim while driving when the target's belief moves (with beliefs only).
  /// `coarse`: arrive within the success checks' position and heading tolerances instead of
  /// the navigation's own (a look needs the camera pointed, not the base parked).
  Phase Navigate(std::function<Pose2()> target, bool track, bool coarse = false);
  Phase MoveHand(std::string name, std::function<Eigen::Isometry3d()> X_WG_target);
  Phase Grip(bool close);
  Phase Wait(double duration_s);
  /// The base's commanded velocity down to rest at the acceleration bound.
  Phase Stop();
  /// put-down and stack after the pre-place pose: place, release, retreat, carry.
  void AppendPlaceAndRetreat();

  Pose2 PreGraspPose(int object);
  // Hand targets computed as their phase starts; each sets closing_yaw_.
  /// Above the object's grasp point by the approach height.
  Eigen::Isometry3d ApproachPose(int object);
  /// Above where the held object will rest on the surface at reach ahead of the base.
  Eigen::Isometry3d PrePlaceOnSurfacePose(int held);
  /// Above where the held object will rest on top of object `base`.
  Eigen::Isometry3d PrePlaceOnObjectPose(int held, int base);
  Eigen::Isometry3d X_WB() const;  // believed base pose
  /// Where the robot believes `object` is. For a target it will touch (`to_touch`) and has
  /// never perceived, sets reason_ (the phase then fails).
  Eigen::Isometry3d BelievedX_WO(int object, bool to_touch = true);
  /// Top-down hand pose with the fingers closing along world yaw `closing_yaw`.
  static Eigen::Isometry3d TopDown(const Eigen::Vector3d& p_W, double closing_yaw);
  double ClosingYaw(int object);
  /// The carry pose's height: min_carry_height_m, or carry_above_table_m over the table.
  double CarryHeight() const;
  Eigen::Isometry3d CarryPose() const;
  /// Present pose: ManipulationParams::present_x_m, present_y_m at the carry height.
  Eigen::Isometry3d PresentPose() const;
  /// Hand pose that puts the held object's centre at p_WO (keeping the current grip offset).
  Eigen::Isometry3d PlaceHand(int held, const Eigen::Vector3d& p_WO, double closing_yaw);

  std::string CheckInHand(int object) const;
  std::string CheckResting(int object) const;
  std::string CheckOn(int top, int base) const;
  std::string CheckAtPose(const Pose2& target) const;
  std::string CheckAtObject(int object) const;

  World* world_;
  const ObjectBeliefs* beliefs_;  // null: the oracle
  // The scenario's tuning (validated by Episode).
  const NavigationParams& navigation_;
  const ManipulationParams& manipulation_;
  const SuccessCheckParams& checks_;
  std::vector<Phase> phases_;
  std::function<std::string()> success_check_;  // empty string on success
  std::size_t phase_ = 0;
  bool phase_started_ = false;
  double phase_start_s_ = 0.0;
  double deadline_s_ = 0.0;
  std::string reason_;

  // State of the running phase.
  Pose2 nav_target_;
  Eigen::Vector3d nav_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d hand_from_ = Eigen::Isometry3d::Identity();  // in the base frame
  Eigen::Isometry3d hand_to_ = Eigen::Isometry3d::Identity();
  double hand_duration_s_ = 0.0;
  Eigen::VectorXd q_command_;
  Eigen::VectorXd q_from_, q_to_;  // joint-space ends of the running hand move once the
  double s_from_ = 0.0;            //   straight line was left (at path parameter s_from_)
  bool joint_space_ = false;
  double closing_yaw_ = 0.0;
};

}  // namespace faultline::sim
