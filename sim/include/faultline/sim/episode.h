#pragma once
/// @file
/// One episode: a fresh World for a scenario, its plan executed action by action
/// by the physical controllers, each action's success judged from ground truth (true
/// base and object poses, SuccessCheckParams). This is the simulator's truth: the
/// robot's own perception-based monitor (tools/src/monitor.h) decides in the episode
/// loop, which runs the episode with ContinueAfterFailure and records this truth
/// next to the monitor's verdict for scoring.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "faultline/robots/robot_model.h"
#include "faultline/sim/faults.h"
#include "faultline/sim/object_beliefs.h"
#include "faultline/sim/stage_time.h"
#include "faultline/sim/world.h"
#include "faultline/sim/world_config.h"

namespace faultline::sim {

enum class ActionStatus { kInExecution, kSuccess, kFailure };
const char* StatusName(ActionStatus status);

struct ActionRecord {
  std::string action;  ///< "pick-up(red_box)"
  ActionStatus status = ActionStatus::kInExecution;
  double start_s = 0.0;
  double end_s = 0.0;
  std::string reason;  ///< why it failed (empty on success)
};

struct ObjectState {
  std::string name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

/// What the diagnostic look does (Episode::StartLook): the hand lifted clear and to the carry
/// pose, out of the camera's view, or with `present_held` to the present pose, where the
/// camera sees what the hand holds; the base brought to the believed heading `yaw_rad`, in
/// place or, with `stand_xy_m`, at that believed position (the holonomic base drives there);
/// then `dwell_s` still.
struct LookCommand {
  double yaw_rad = 0.0;
  std::optional<Eigen::Vector2d> stand_xy_m;
  double dwell_s = 1.0;
  bool present_held = false;
};

enum class EpisodeStatus {
  kRunning,
  kSucceeded,  ///< every action succeeded
  kFailed,     ///< an action failed; the rest of the plan was not run (unless
               ///< ContinueAfterFailure)
  kInvalid,    ///< the physics blew up; see invalid_reason
};
const char* EpisodeStatusName(EpisodeStatus status);

struct EpisodeResult {
  EpisodeStatus status = EpisodeStatus::kRunning;
  std::string invalid_reason;
  std::vector<ActionRecord> actions;   ///< the actions started so far
  std::vector<ObjectState> final_objects;
  double sim_time_s = 0.0;
  /// The injected faults (ground truth), in scenario order; filled once done.
  std::vector<FaultRecord> faults;
};

/// The objects of `scenario` with its jitter applied, drawn from the pose-jitter
/// stream of `seed` (one x, y, yaw triple per object, in scenario order).
std::vector<ObjectSpec> JitteredObjects(const Scenario& scenario, std::uint64_t seed);

class ActionController;

/// An episode in progress; step it until done(). Non-copyable, non-movable.
class Episode {
 public:
  /// Builds the world for `scenario` with `seed` (jitter, noise and fault streams)
  /// and the fault injector for scenario.faults. `scenario` and `robot` must outlive
  /// the episode. Throws FaultSpecError (a std::invalid_argument) for a fault that
  /// does not fit the scenario, and std::invalid_argument for invalid navigation,
  /// manipulation or success-check params (Validate*Params in world_config.h).
  Episode(const Scenario& scenario, const robots::RobotModel& robot, std::uint64_t seed);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;
  Episode(Episode&&) = delete;
  Episode& operator=(Episode&&) = delete;

  /// One physics step with the current action's controller, between the fault
  /// injector's BeforeStep and AfterStep; returns that action's status after the step
  /// (kSuccess/kFailure on the step it finished). Once done(), does nothing and
  /// returns kFailure.
  ActionStatus Step();
  /// From now on a failed action (by the ground-truth check) does not end the
  /// episode: the next action starts, as on a robot whose own monitor, not the
  /// simulator, decides when to stop. The episode then ends kFailed after the last
  /// action if any action failed.
  void ContinueAfterFailure();
  /// The controllers take their targets from `beliefs` (which must outlive the episode)
  /// from the next action on, re-aiming a drive whenever the target's belief moves; null
  /// (the default) is the oracle, World::BelievedX_WO, with targets fixed when a phase
  /// starts.
  void SetObjectBeliefs(const ObjectBeliefs* beliefs);
  /// From now on each Step() adds the time of the action's controller (targets, inverse
  /// kinematics, drive commands) to `controllers` and that of the fault hooks and the world
  /// step to `physics` (both must outlive the episode; null, the default, times nothing).
  void SetStepTimes(StageTime* controllers, StageTime* physics);
  /// The diagnostic look, after the robot's own monitor stopped the running action: that
  /// action ends where it is (its record keeps the status of its last step, kInExecution
  /// when it was still running), and `look` runs instead (LookCommand). Faults keep acting
  /// as during the stopped action. It may follow the plan's last action, which ended the
  /// episode. Step() then steps the look, and the episode is done (kFailed) when it ends,
  /// however it ends. Throws std::logic_error before any action ran, with invalid physics,
  /// or while looking.
  void StartLook(const LookCommand& look);
  bool looking() const { return looking_; }
  bool done() const;
  /// Index of the running action (== plan size once done).
  int current_action() const;
  World& world();
  const World& world() const;
  /// For the perception loop: apply faults().PerturbScene to each camera frame's scene and
  /// faults().ObserveFrame to the rendered frame.
  FaultInjector& faults();
  const FaultInjector& faults() const;
  /// The record so far; final objects are filled once done().
  const EpisodeResult& result() const;

 private:
  void StartNextAction();
  void Finish(EpisodeStatus status);

  const Scenario& scenario_;
  std::unique_ptr<World> world_;
  std::unique_ptr<ActionController> controller_;
  FaultInjector faults_;
  int action_ = 0;
  const ObjectBeliefs* beliefs_ = nullptr;
  bool continue_after_failure_ = false;
  bool any_failed_ = false;
  bool looking_ = false;
  StageTime* controller_time_ = nullptr;
  StageTime* physics_time_ = nullptr;
  EpisodeResult result_;
};

/// Runs a whole episode headless.
EpisodeResult RunEpisode(const Scenario& scenario, const robots::RobotModel& robot, std::uint64_t seed);

}  // namespace faultline::sim
