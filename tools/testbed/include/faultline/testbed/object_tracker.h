#pragma once
/// @file
/// The executor's estimate of where each object is, the controllers' only source of
/// targets with perception in the loop (ControlMode::kPerceived). It sees what the
/// monitor sees: perceived predicates in the believed world frame and the hand pose from
/// the arm's encoders on the believed base; never the simulator's ground truth.
///
///  - Each object starts at its pose in the task (the scenario's object list, without the
///    episode's jitter: what the robot was told), not yet perceived (a drive may aim there; a grasp may not).
///  - A perception tick that detects object o (the detector's identity is the monitor's
///    association) moves o's estimate to the detection's position. A box's yaw comes from
///    the detections that carry one (perception's footprint fit, modulo a quarter turn: a
///    box's grasp faces repeat every quarter turn): their running circular mean with
///    memory kYawMemory per detection, taken once the recent fits agree (resultant length
///    at least kYawMinAgreement), resolved to the quarter turn nearest the estimate so far
///    (the task's yaw at first). Tracked while in view, remembered when not. A detection
///    that rests on another object (not onground) takes its height from the estimate of
///    the object under it and the two objects' known heights: perception measures such an
///    object's bottom from its lowest visible points, which the one below partly hides,
///    and a stack placed on it by that height would be dropped from a centimetre up.
///  - The object the executor is grasping or carrying (from the start of its pick-up to the
///    end of its put-down or stack) is not re-placed by detections: the hand covers it
///    while it closes, and what is left of its top face is not its centre.
///  - While the executor believes it holds o (its fingers were commanded closed on o and
///    their encoders show them at rest: Monitor::Expect's `holding`), o moves with the
///    hand: its pose in the grasp frame is fixed once per grasp (from the pick-up to the end
///    of the put-down or stack), when the grip first closed, before the lift,
///    from the estimate and what the robot knows of its gripper: the fingers' symmetric
///    linkage centres the object between the pads (zero offset along the closing axis,
///    the grasp frame's +y), and closing pads square a box's faces with them (its yaw
///    snaps to the nearest quarter turn of the closing direction). After release the estimate stays where the hand left it until o
///    is seen again. Whether o really is in the hand is the monitor's question (the pads).

#include <complex>
#include <vector>

#include <Eigen/Geometry>

#include "faultline/isolation/observation.h"
#include "faultline/sim/object_beliefs.h"
#include "faultline/sim/world_config.h"

namespace faultline::testbed {

class ObjectTracker final : public sim::ObjectBeliefs {
 public:
  explicit ObjectTracker(const sim::Scenario& scenario);

  /// One perception tick: `obs` from perception, `X_WG` the grasp frame the robot
  /// believes (believed base pose times the arm's forward kinematics at its encoders),
  /// `grasping` the object of the running grasp (Monitor::grasp_object) and `holding`
  /// the object the executor believes in its hand (kNoObject: none).
  void Update(const isolation::Observation& obs, const Eigen::Isometry3d& X_WG, int grasping, int holding);

  /// Perceived once o has been detected at least once; X_GO set while held.
  sim::ObjectBelief Belief(int index) const override;

 private:
  /// Height of object `o` resting at p_W (xy) on the highest tracked object under it (lower,
  /// footprints overlapping), or p_W.z() when none is.
  double RestingHeight(int o, const Eigen::Vector3d& p_W) const;

  /// Folds one detection's yaw fit (modulo a quarter turn) into o's estimate.
  void UpdateYaw(int o, double yaw_mod_quarter);

  /// Weight of the previous fits against a new one: about five ticks of memory (half a
  /// second at 10 Hz), long enough to average a fit's noise of a few degrees, short enough
  /// to follow a block that was knocked round. [-]
  static constexpr double kYawMemory = 0.8;
  /// The fits agree when their resultant length (on four times the angle) is at least
  /// this fraction of their weight: 0.9 holds for a spread of about +-6 degrees of yaw. [-]
  static constexpr double kYawMinAgreement = 0.9;

  std::vector<sim::ObjectBelief> tracks_;
  std::vector<Eigen::Vector3d> size_m_;  // each object's (x, y, z) extent, from the scenario
  std::vector<std::complex<double>> yaw_sum_;  // per object: decayed sum of exp(4i yaw)
  std::vector<double> yaw_weight_;             // per object: decayed count of fits
  int captured_ = isolation::kNoObject;  // the grasped object X_GO_ belongs to
  int held_ = isolation::kNoObject;      // the object moving with the hand this tick
  Eigen::Isometry3d X_GO_ = Eigen::Isometry3d::Identity();  // the held object in the grasp frame
};

}  // namespace faultline::testbed
