#pragma once
/// @file
/// Single scenarios from their files, as `faultline run` and `faultline render` use them.

#include <cstdint>
#include <optional>
#include <string>

#include "faultline/record/episode_record.h"
#include "faultline/testbed/episode_loop.h"
#include "faultline/testbed/scenario_loader.h"

namespace faultline::testbed {

struct ScenarioRunOptions {
  std::string scenario_path;
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  std::string params_path;            ///< isolator parameters; empty: the bundled default
  std::optional<ControlMode> control;  ///< overrides the scenario's control mode
  EpisodeOptions episode;             ///< debug frames and the isolator-input trace
};

/// Loads the scenario, its robot and the isolator parameters and runs one episode (index
/// 0). Throws on bad input (YamlError, robots::UrdfError, InputError).
record::EpisodeRecord RunScenarioFile(const ScenarioRunOptions& options);

/// Renders the initial scene of `scenario_path` from the robot's camera into `out_dir`
/// (created if missing): rgb.png (8-bit RGB), depth.png (16-bit, millimetres, 0 = no
/// reading) and camera.json {width, height, fx, fy, cx, cy, X_WC (4x4 row-major),
/// renderer}. Camera frame: OpenCV convention (+Z forward, +X right, +Y down).
void RenderInitialScene(const std::string& scenario_path, const std::string& out_dir);

}  // namespace faultline::testbed
