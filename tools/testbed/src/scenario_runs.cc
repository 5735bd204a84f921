#include "faultline/testbed/scenario_runs.h"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "faultline/common/data_paths.h"
#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/perception/perception.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/world.h"
#include "faultline/testbed/scenario_loader.h"
#include "faultline/testbed/senses.h"

namespace faultline::testbed {

record::EpisodeRecord RunScenarioFile(const ScenarioRunOptions& options) {
  Scenario scenario = LoadScenario(options.scenario_path);
  if (options.control) scenario.control = *options.control;
  const std::string params_path = options.params_path.empty() ? common::DefaultParamsPath() : options.params_path;
  isolation::IsolatorParams params = isolation::LoadParamsFile(params_path);
  try {
    CheckParamsFitScenario(params, scenario);  // before the camera and the world are built
  } catch (const InputError& e) {
    throw InputError(params_path + ": " + e.what());
  }
  EpisodeRunner runner(std::move(params), learned::LoadForestBeside(params_path));
  return runner.Run(scenario, options.seed.value_or(scenario.seed), 0, options.episode);
}

void RenderInitialScene(const std::string& scenario_path, const std::string& out_dir) {
  const sim::Scenario scenario = LoadScenario(scenario_path);
  const robots::RobotModel robot = robots::LoadRobotModel(scenario.world.robot.urdf_path);
  const sim::World world(scenario.world, robot);
  sim::RenderScene scene;
  world.FillRenderScene(&scene);
  sim::Camera camera(scenario.world.camera);
  const Eigen::Isometry3d X_WC = world.X_WC();
  sim::CameraFrame rendered = camera.Render(scene, X_WC);

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) throw InputError(out_dir + ": cannot create the output directory: " + error.message());
  // X_RC is irrelevant for images; the world pose stands in for the base.
  const perception::RgbdFrame frame = ToPerceptionFrame(std::move(rendered), Eigen::Isometry3d::Identity());
  try {
    perception::SaveRgbPng(out_dir + "/rgb.png", frame);
    perception::SaveDepthPngMm(out_dir + "/depth.png", frame);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  nlohmann::json j;
  j["width"] = frame.width;
  j["height"] = frame.height;
  j["fx"] = frame.intrinsics.fx;
  j["fy"] = frame.intrinsics.fy;
  j["cx"] = frame.intrinsics.cx;
  j["cy"] = frame.intrinsics.cy;
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back({X_WC.matrix()(r, 0), X_WC.matrix()(r, 1), X_WC.matrix()(r, 2), X_WC.matrix()(r, 3)});
  }
  j["X_WC"] = rows;
  j["renderer"] = sim::Camera::RendererName();
  common::WriteFileAtomic(out_dir + "/camera.json", j.dump(2) + "\n");
}

}  // namespace faultline::testbed
