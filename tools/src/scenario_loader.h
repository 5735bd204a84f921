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
///          "stack(o, b)", "unstack(o, b)"]   # quote multi-argument actions in [..]
///   jitter: {position_m, yaw_deg}        # optional per-episode pose jitter
///   gripper: {grip_force_N, close_speed_mps, open_force_N, pressure_noise_N}
///   physics: {dt_s, solver_iterations, gravity_mps2, ground_friction, max_speed_mps}
///   time_limits: {move_s, manipulate_s}
///   faults: []                           # fault injection is a later issue: must be empty

#include <string>

#include "faultline/sim/world_config.h"

namespace faultline::tools {

/// Loads and validates `path`. Throws faultline::yaml::YamlError.
sim::Scenario LoadScenario(const std::string& path);

/// Same for YAML text; relative URDF paths resolve against `base_dir`.
sim::Scenario LoadScenarioFromString(const std::string& text, const std::string& source_name,
                                     const std::string& base_dir);

}  // namespace faultline::tools
