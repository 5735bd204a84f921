#pragma once
/// @file
/// Reads a scenario file (DESIGN.md section 6) into sim::Scenario, strictly:
/// unknown keys, wrong types and impossible values (negative mass, overlapping
/// objects, an object below the floor, unknown actions, objects or locations in the
/// plan) are faultline::yaml::YamlError naming the file, line and key.
///
/// Format (lengths in m, masses in kg, angles in rad unless the key says _deg):
///   name: transport-basic                # required
///   seed: 7                              # default 0; `faultline run --seed` overrides
///   robot: {urdf: ../robots/urdf/faultline_mm.urdf, pose: [x, y, yaw]}
///                                        # urdf relative to the scenario file
///   camera: {width, height, fov_deg, rate_hz, near_m, far_m}     # optional
///   objects:                             # required, at least one
///     - {name, shape: box|cylinder, size: [sx, sy, sz] | [diameter, height],
///        mass, color: [r, g, b], friction, pose: [x, y, z, yaw]}
///   table: {center: [x, y], yaw, size: [sx, sy, height], color, friction}  # optional
///   locations: {dest: [x, y, yaw]}       # robot base poses for move-to-loc
///   plan: [move-to-obj(o), pick-up(o), move-to-loc(l), put-down(o),
///          "stack(o, b)", "unstack(o, b)"]   # quote multi-argument actions in [..];
///                                        # at most isolation::kDefaultMaxNodes (256) actions
///   jitter: {position_m, yaw_deg}        # optional per-episode pose jitter
///   control: perceived | oracle          # default perceived: the controllers aim at what
///                                        # perception and the world model believe; oracle:
///                                        # at the true objects through the believed base
///   gripper: {grip_force_N, close_speed_mps, open_force_N, pressure_noise_N}
///   physics: {dt_s, solver_iterations, gravity_mps2, ground_friction, max_speed_mps}
///   time_limits: {move_s, manipulate_s}
///   navigation, manipulation, success_checks, servo:   # optional; the controllers'
///                                        # sim::*Params, every field by its own name
///   depth_noise: {...}                   # optional; sim::DepthNoiseParams
///   perception: {...}                    # optional; perception::PerceptionParams
///   monitor: {...}                       # optional; testbed::MonitorParams
///   faults:                              # optional; injected ground truth (sim/faults.h)
///     - {type: vision|gripper|localization|external,
///        mode: ...,          # vision: degrade (default), misidentify, flicker;
///                            # gripper: weak (default), no_close, drop;
///                            # localization: bias (default), jump, drift;
///                            # external: move (default), remove, knock
///        target: o,          # object name; vision and external only
///        as: o2,             # misidentify only: the object whose colour o takes
///        onset: {action: i, time_s: t},   # required; plan index, s after its start
///        persistent: true,   # false: intermittent, ends after duration_s [s]
///        intensity: x,       # vision, gripper weak: [0, 1]; localization: [0, 10]
///                            # m (bias, jump) or m/s (drift)
///        direction_deg: a,   # localization: offset direction in W
///        yaw_deg: y,         # jump: yaw error, [-180, 180]
///        offset: [x, y]}     # external: displacement [m] (knock: its direction)
///   A key the fault's mode ignores (intensity of a knock, duration_s of a
///   persistent fault) is an error, as are unknown objects and modes.

#include <optional>
#include <string>

#include "faultline/isolation/params.h"
#include "faultline/perception/perception.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/sim/world_config.h"
#include "faultline/testbed/monitor.h"

namespace faultline::testbed {

/// Where the action controllers take their targets from.
enum class ControlMode {
  /// From the robot's own perception and world model (ObjectTracker): a vision fault
  /// changes what the robot does, as on a real robot.
  kPerceived,
  /// The ablation: from World::BelievedX_WO, the true objects through the believed base
  /// pose, as if perception were perfect.
  kOracle,
};
const char* ControlModeName(ControlMode mode);  ///< "perceived", "oracle"
std::optional<ControlMode> ParseControlMode(const std::string& name);

/// A scenario as the testbed runs it: the simulated world, plan and faults (sim::Scenario,
/// all the simulator sees) and the parameters of the robot's senses and software in the
/// loop, which the simulator never sees.
struct Scenario : sim::Scenario {
  sim::DepthNoiseParams depth_noise;       ///< the camera's structured-light noise model
  perception::PerceptionParams perception;  ///< the perception pipeline's tuning
  MonitorParams monitor;                    ///< the execution monitor's tolerances
  ControlMode control = ControlMode::kPerceived;
};

/// Loads and validates `path`. Throws faultline::yaml::YamlError.
Scenario LoadScenario(const std::string& path);

/// Same for YAML text; relative URDF paths resolve against `base_dir`.
Scenario LoadScenarioFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_dir);

/// Checks, before any episode runs, that `params` can isolate every episode of `scenario`:
/// the parameters' detection_checks (when listed) hold every check of the monitor's, every
/// action of the plan has a row in the relation table whose object arguments the action
/// has, and a scenario with the diagnostic look on has the `observe` row (one object
/// argument). Throws InputError naming the scenario, the plan step and the row.
void CheckParamsFitScenario(const isolation::IsolatorParams& params, const Scenario& scenario);

}  // namespace faultline::testbed
