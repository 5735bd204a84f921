#pragma once
/// @file
/// Fault injection (DESIGN.md section 5): perturbations of the simulated world and
/// sensors, never of the isolator's inputs. A FaultInjector is built per episode
/// from the scenario's fault list and the episode seed; the episode loop calls it
/// once per physics step (world-side effects) and once per camera frame (vision).
///
/// Fault kinds and what they perturb:
///  - vision(o): the rendered appearance of o. `degrade` mixes o's colour toward
///    the grey of the ground by `intensity` (1 = indistinguishable from it),
///    `misidentify` blends it toward the colour of object `as` by `intensity` (1, the
///    default: exactly that colour), `flicker` applies `degrade` at full strength on
///    each camera frame with probability `intensity` (one draw per frame while
///    active, from the episode seed's flicker stream).
///  - gripper: `weak` scales the finger motors' force bound by `intensity` (slip or
///    drop while carrying), `no_close` stops the fingers from closing at all (force
///    bound 0 while active: the fingers stay where they are), `drop` releases the
///    grip (force bound 0) at onset, wherever the hand is. Several gripper faults
///    multiply their scales.
///  - localization: the odometry (World::base_pose) is offset from the truth.
///    `bias` adds a constant offset of `intensity` metres along `direction_deg`
///    (world frame) at onset, `jump` is the same but with a yaw error of
///    `yaw_deg` too, `drift` grows the offset at `intensity` m/s from onset (and
///    odometry's velocity, World::base_velocity, includes that rate). Several
///    localization faults add their offsets.
///  - external(o): another agent acts on o through physics (forces and torques on
///    the body, contacts resolved by Bullet; nothing is teleported): `move` slides it
///    along the support by `offset` [x, y] metres, `remove` lifts it, carries it
///    `offset` metres sideways and holds it 2 m above the ground (above the camera,
///    beyond the arm: out of the workspace), `knock` tips it (and whatever stands on
///    it) over toward `offset`'s direction. The agent lets go when its job is done
///    (move, knock) or when the fault ends (an intermittent remove drops the object).
/// Onset: `time_s` after the start of plan action `action` (if the caller first
/// reports a later action, after that one's start). `persistent: false` ends the
/// fault `duration_s` after onset (intermittent): gripper and odometry return to
/// nominal, vision stops, the agent lets go.
///
/// A fault *manifests* when it changed what the robot sensed or did:
///  - vision: it changed o's colour (by at least one 8-bit level in some channel) on a
///    camera frame perception consumed, and on that frame at least `min_pixels` of the
///    pixels perception consumes showed o (ConsumedPixels; the frame's labels, so
///    occlusion counts: o hidden by the hand or another object shows nothing);
///  - gripper: it was active while a pad touched an object, or while the fingers were
///    commanded closed on one (centred within 5 cm of the grasp frame), and the force it
///    takes from the fingers' bound, (1 - scale) grip_force_N (scale: a weak fault's
///    intensity, 0 for no_close and drop), exceeds the pads' noise (pressure_noise_N):
///    then the pad forces or the finger motion differ from the unfaulted command's;
///  - localization: the believed pose differed from the truth by more than 1 cm or
///    1 degree at some step;
///  - external: the agent displaced o by more than 1 cm from its onset position.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "faultline/sim/fault_spec.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/random.h"
#include "faultline/sim/render_scene.h"

namespace faultline::sim {

class World;

/// What happened to one injected fault during the episode (ground truth for scoring).
struct FaultRecord {
  FaultSpec spec;
  bool started = false;     ///< the onset was reached
  double start_s = 0.0;     ///< simulated time of onset (when started)
  bool manifested = false;
  double manifested_s = 0.0;  ///< simulated time it first manifested (when manifested)
};

/// The pixels of a camera frame perception consumes, for a vision fault's manifestation:
/// every `stride`-th pixel in u and v from (0, 0), with a depth return in (0, max_range_m]
/// (after the self filter; the depth noise, applied later, is not modelled here).
struct ConsumedPixels {
  int stride = 1;
  double max_range_m = 0.0;
  /// A vision fault manifests on a frame where at least this many consumed pixels show o.
  int min_pixels = 1;
};

class FaultInjector {
 public:
  /// `seed` is the episode seed (flicker draws use their own stream of it). The faults
  /// are taken as given: validate them first (ValidateFault, as sim::Episode does).
  FaultInjector(std::vector<FaultSpec> faults, std::uint64_t seed);

  /// Before each physics step: starts and ends faults by the running action's index
  /// and start time, applies gripper, localization and external effects to `world`.
  void BeforeStep(World* world, int action_index, double action_start_s);
  /// After each physics step: updates manifestation of world-side faults.
  void AfterStep(const World& world);
  /// On each camera frame, before rendering: applies vision faults to the scene built
  /// by World::FillRenderScene.
  void PerturbScene(const World& world, RenderScene* scene);
  /// After that frame is rendered (and self-filtered): records the manifestation of the
  /// vision faults PerturbScene changed it by, from `frame`'s labels and depth.
  void ObserveFrame(const CameraFrame& frame, const ConsumedPixels& consumed, double time_s);

  const std::vector<FaultRecord>& records() const;

 private:
  /// Per fault: onset bookkeeping, and the external agent's plan.
  struct State {
    bool anchored = false;  ///< the onset's reference action has been reported
    double onset_s = 0.0;   ///< absolute onset time once anchored
    bool applied = false;   ///< its effect was applied in the current step
    bool changed_frame = false;  ///< vision: it changed o's colour in the current frame
    bool agent_done = false;  ///< external: the agent finished and let go
    Eigen::Vector3d p_onset_W = Eigen::Vector3d::Zero();  ///< o's centre at onset
    Eigen::Matrix3d R_onset_W = Eigen::Matrix3d::Identity();
    int up_axis = 2;  ///< o's body axis nearest +z at onset
    /// move/remove: the set point's path, walked at the agent's speed from onset.
    std::vector<Eigen::Vector3d> path_W;
  };

  bool Active(std::size_t k, double time_s) const;
  void StartExternal(std::size_t k, const World& world);
  void ActExternal(std::size_t k, World* world);

  std::vector<FaultRecord> records_;
  std::vector<State> states_;
  RandomStream flicker_;
};

}  // namespace faultline::sim
