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
/// The verdict at an action's end is the majority over its last end_vote_frames frames.
///
/// Invariants, checked every perception tick while an action runs (Watch); one that holds
/// false for debounce_ticks ticks in a row is a failure of the running action:
///  - held: the object the executor believes in its hand is in it (the pads press);
///  - grip: while holding, the pads' summed force is within [min, max]_grip_fraction of
///    what the grasp commanded (both fingers at sim::GripperParams::grip_force_N);
///  - still: an object the action does not manipulate (the target of move-to-obj included,
///    a pick-up's until the fingers are commanded closed on it, and a stack's support until
///    they are commanded open over it), expected in view, is
///    seen within moved_tolerance_m of where it is believed (plus half its footprint when
///    another object is believed on it, as its top is then hidden);
///  - seen: such an object, with nothing believed on it, detected earlier in the action, is
///    detected still, while its whole footprint is in the image and clear of the robot's
///    own links (an object perception never picked out, e.g. small and far, is no evidence
///    either way; one cut by the border or the arm loses its template match).
///  - pose: the reference markers seen (isolation::Observation::markers), each against its
///    place in the map: all of them more than pose_tolerance_m off says the robot is not where
///    it believes. No marker in view is no evidence either way.
/// The pose check is part of every action's verdict at its end as well.
/// An object first seen after the first look is anchored where it is seen when that is
/// within anchor_gate_m of the task's pose (else "still" fails for it).

#include <array>
#include <optional>
#include <string>
#include <utility>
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

  /// An invariant must fail this many perception ticks in a row to be a detection: one
  /// frame's miss of a detector is not a failure. Costs (debounce_ticks - 1) ticks of
  /// latency (0.2 s at 10 Hz). [ticks, >= 1]
  int debounce_ticks = 3;
  /// The end-of-action verdict is the majority of the verdicts on the action's last this
  /// many frames (a tie succeeds; 1 judges the last frame alone). [frames, >= 1]
  int end_vote_frames = 3;
  /// "still": an object is where believed when seen within this [m] (plus half its
  /// footprint when covered, as above). The anchor and each later sighting are one frame's
  /// estimate each: on the 300 episodes of the fault-free campaign the difference never
  /// exceeded 2.1 cm (43,220 sightings of uncovered objects, one above 2 cm). Below a
  /// knocked block's displacement: a 5 cm cube tipped over an edge moves 3-4 cm. The task's
  /// pose jitter of objects not yet anchored is not an issue (they are anchored on sight).
  double moved_tolerance_m = 0.03;
  /// "grip": the summed pad force while holding within these fractions of the commanded
  /// one (fault-free it stays within 2% of it while carrying a 0.1 kg block). [-]
  double min_grip_fraction = 0.5;
  double max_grip_fraction = 1.5;
  /// "pose": the nearest of the markers seen to its map position further than this says
  /// the base is not where believed [m]. A marker's centre is measured within about 1 cm
  /// (perception's extents on a noisy floor, up to 2.5 m away); the smallest localization
  /// error worth a detection is half a block's reach margin.
  double pose_tolerance_m = 0.05;

  /// The diagnostic look after a detection, before isolating (testbed::EpisodeRunner): the
  /// hand out of the camera's view, or showing the camera the look's object when the pads
  /// hold it (Look::present), the base turned toward the failed action's object (or,
  /// when that is in the hand or the action has none, the nearest reference marker; when
  /// the pads lost the look's object, toward where it landed, standing back so the camera
  /// sees it there: Look::dropped), and
  /// look_dwell_s of perceiving still. Its ticks reach the isolator as one more step,
  /// observe(o). A campaign can turn it off (diagnostic_look: false).
  bool look = true;
  /// Ten perception ticks at 10 Hz: as many as the debounce window and the end vote take
  /// three times over, so the look's evidence is not a single frame's. [s]
  double look_dwell_s = 1.0;
};

/// A per-tick invariant that failed (Monitor::Watch).
struct Violation {
  std::string check;   ///< held | grip | still | seen | pose
  std::string detail;  ///< what was seen, for a person
  /// The object the check is about (still, seen: any object watched in view, not only the
  /// action's); kNoObject for the others.
  int object = isolation::kNoObject;
};

/// Throws std::invalid_argument naming the field: every distance and angle finite and > 0
/// (the visibility margin >= 0), reach_min_m < reach_max_m, tick counts >= 1,
/// 0 < min_grip_fraction < 1 < max_grip_fraction.
void ValidateMonitorParams(const MonitorParams& params);

/// Every check a Verdict can name: the end-of-action effects, then the per-tick invariants
/// (Violation::check). A parameter file's detection_checks must list them all.
inline constexpr std::array<const char*, 6> kVerdictChecks = {"effect", "held", "grip", "still", "seen", "pose"};

struct Verdict {
  bool success = true;
  std::string reason;  ///< why not (empty on success)
  /// Which check failed (record::Detection::check): effect, or pose when the markers
  /// contradict the believed pose; a Violation's check when the action was stopped.
  std::string check = "effect";
  /// The stopping Violation's object (kNoObject for the effects and the others).
  int object = isolation::kNoObject;
};

class Monitor {
 public:
  Monitor(const sim::Scenario& scenario, const MonitorParams& params);

  /// Initialises the world model from the task's object poses, re-anchored on the
  /// detections of the first look; stores the camera mount and intrinsics.
  void Anchor(const isolation::Observation& first_look, const Eigen::Isometry3d& X_RC,
              const sim::CameraIntrinsics& intrinsics, const sim::CameraParams& camera);
  void BeginAction(int action_index);
  /// The expectation for the isolator at this tick. `robot_rays` casts rays from the
  /// camera against the robot's own links (the self filter's hull, known from the robot's
  /// model and joint encoders): an object behind the arm is not expected to be seen.
  /// While something is expected in the hand, the expectation has the force the grasp
  /// commands (Expectation::grip_force_N). `grasp_closed`: the executor has commanded its
  /// fingers closed and their encoders show them at rest (on an object, or shut on nothing). During pick-up the target
  /// is expected in the hand from then on; during put-down and stack until the fingers
  /// are commanded open. The object put down or stacked is not expected at its old place
  /// while the action runs: moving it is the action's effect, judged at the end.
  /// During a look that presents the held object (Look::present), that object is expected
  /// in the hand at `in_hand_p_W` (where the executor believes the hand holds it: the grasp
  /// frame from the arm's encoders on the believed base and the object's pose in it), and
  /// seen there unless outside the image or behind the robot's links; not seen without it.
  /// During a look for a dropped object (Look::dropped), that object is expected on the
  /// ground where it lands (Look::drop_p_W).
  isolation::Expectation Expect(const sim::Pose2& base_believed, const sim::SceneRays& robot_rays,
                                bool close_commanded, bool grasp_closed,
                                const std::optional<Eigen::Vector3d>& in_hand_p_W = std::nullopt) const;
  /// The running action's expected effects against `obs` (one frame).
  Verdict Judge(const isolation::Observation& obs, const sim::Pose2& base_believed) const;
  /// Keeps one tick's predicates and believed base pose among the running action's last
  /// end_vote_frames frames.
  void Remember(const isolation::Observation& obs, const sim::Pose2& base_believed);
  /// The verdict at the action's end: Judge on each remembered frame, the majority wins (a
  /// tie succeeds); a failure carries the reason of the last failing frame. Success when
  /// nothing was remembered.
  Verdict JudgeAtEnd() const;
  /// One tick of the running action: the invariants above against `obs` and this tick's
  /// expectation (from Expect); the first that has now failed debounce_ticks ticks in a
  /// row, if any. Also anchors objects seen for the first time. The counts restart with
  /// each action.
  /// `base_believed` and `robot_rays` as for Expect; `close_commanded`: the executor has
  /// commanded its fingers closed.
  std::optional<Violation> Watch(const isolation::Observation& obs, const isolation::Expectation& expect,
                                 const sim::Pose2& base_believed, const sim::SceneRays& robot_rays,
                                 bool close_commanded);
  /// After a success: the world model takes the action's effects (an object put down or
  /// stacked is where the latest remembered frame that saw it put it).
  void Commit();

  /// What the diagnostic look after the failed running action looks at.
  struct Look {
    /// The observe step's argument: the object the detection named (Verdict::object) when
    /// it is not in the hand, else the action's first object, or for an action without one
    /// the object believed in the hand.
    int object = isolation::kNoObject;
    /// The believed heading to turn to: toward the named object, else the first of the
    /// action's objects not believed in the hand, else the current one. [rad]
    double yaw_rad = 0.0;
    /// The object is in the hand (the pads pressed on it at the last tick): the hand
    /// presents it to the camera (sim::Episode::StartLook's present pose), and Expect has it
    /// there, in view, from then on.
    bool present = false;
    /// The object was in the hand and the pads lost it (it fell): the look is at `drop_p_W`,
    /// where it lands on the floor if it left the hand as the hand last held it (with the
    /// hand's velocity, in free fall), and Expect has it there. The base faces it and
    /// stands at `stand_xy_m`, where the camera's optical axis meets it (the middle of the
    /// image: close by, the floor it fell on is below the image or behind the base).
    bool dropped = false;
    Eigen::Vector3d drop_p_W = Eigen::Vector3d::Zero();
    /// Where the base stands for the look (believed frame); none: it turns in place.
    std::optional<Eigen::Vector2d> stand_xy_m;
  };
  /// Where the grasp frame was, and how fast it moved, at the last tick the pads held
  /// `object` while the executor expected it in the hand (believed world frame).
  struct LastHeld {
    int object = isolation::kNoObject;
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< [m/s]
    double time_s = 0.0;                            ///< of that tick
  };
  /// The look after the running action failed with a check about `named` (kNoObject:
  /// none), or nullopt when nothing is related to it (no object argument, nothing held,
  /// nothing named). `last_held`: where the hand last held the object it should hold, if
  /// it held one in the failed action or since its grasp.
  std::optional<Look> PlanLook(const sim::Pose2& base_believed, int named = isolation::kNoObject,
                               const std::optional<LastHeld>& last_held = std::nullopt) const;
  /// From now on the running action is over and `look` runs: Expect has the world model
  /// as committed, without the action's own expectations, and the object the look
  /// presents in the hand (Expectation::presented) or looks for where it fell
  /// (Expectation::dropped).
  void BeginLook(const Look& look);
  /// The object the running look presents in the hand, or kNoObject.
  int presented() const { return presented_; }

  /// The object the last grasp was commanded on (for the pressure pads), or kNoObject.
  int grasp_object() const { return grasp_; }

 private:
  const isolation::ObjectPercept* Find(const isolation::Observation& obs, int object) const;
  /// The planar distance of the marker seen nearest to its map position, or nullopt when
  /// no marker is seen.
  std::optional<double> MarkerOffset(const isolation::Observation& obs) const;
  /// Counts one tick of check `c` on object `o` (kNoObject for the hand's) failing or not;
  /// true once it has failed debounce_ticks ticks in a row.
  bool Persists(int c, int o, bool failing);
  /// The summed pad force a grasp commands: both pads at sim::GripperParams::grip_force_N [N].
  double CommandedGrip_N() const { return 2.0 * scenario_.world.gripper.grip_force_N; }
  /// Whether the map believes another object rests on object `o`.
  bool Covered(int o) const;
  /// Whether object `o`, where the map has it, projects wholly into the image with the
  /// visibility margin, no pixel of its footprint's image covered by the robot's links.
  bool WhollyInView(int o, const sim::Pose2& base_believed, const sim::SceneRays& robot_rays) const;

  const sim::Scenario& scenario_;
  MonitorParams params_;
  std::vector<isolation::ExpectedObject> map_;
  int holding_ = isolation::kNoObject;  // committed: held after the last success
  int grasp_ = isolation::kNoObject;    // target of the last grasp command
  int action_ = -1;
  bool looking_ = false;
  int presented_ = isolation::kNoObject;  // the look's object, when it shows it in the hand
  int dropped_ = isolation::kNoObject;    // the look's object, when the pads lost it
  Eigen::Vector3d drop_p_W_ = Eigen::Vector3d::Zero();
  std::vector<char> anchored_;  // per object: seen once and anchored (or checked) since
  std::vector<char> seen_in_action_;  // per object: detected at some tick of the running action
  std::vector<int> failing_;    // per check and object (+1 for the hand): ticks failed in a row
  // The running action's last frames, oldest first (end_vote_frames slots, reused).
  std::vector<std::pair<isolation::Observation, sim::Pose2>> recent_;
  int num_recent_ = 0;
  Eigen::Isometry3d X_RC_ = Eigen::Isometry3d::Identity();
  sim::CameraIntrinsics intrinsics_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace faultline::testbed
