#pragma once
/// @file
/// `faultline render SCENARIO.yaml --out DIR`: the scenario's initial scene from the
/// robot's camera, off-screen. Writes DIR/rgb.png (8-bit RGB), DIR/depth.png (16-bit,
/// millimetres, 0 = no reading) and DIR/camera.json {width, height, fx, fy, cx, cy,
/// X_WC (4x4 row-major), renderer}. Camera frame: OpenCV convention (+Z forward, +X right,
/// +Y down).

#include <string>

#include <CLI/CLI.hpp>

namespace faultline::tools {

/// Renders the initial scene of `scenario_path` into `out_dir` (created if missing).
/// Throws on bad input (YamlError, robots::UrdfError, InputError for an unwritable DIR).
void RenderScenario(const std::string& scenario_path, const std::string& out_dir);

void AddRenderCommand(CLI::App& app);

}  // namespace faultline::tools
