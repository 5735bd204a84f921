#include "render_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "faultline/perception/perception.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/world.h"
#include "scenario_loader.h"
#include "senses.h"

namespace faultline::tools {

void RenderScenario(const std::string& scenario_path, const std::string& out_dir) {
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
  const std::string json_path = out_dir + "/camera.json";
  std::ofstream out(json_path, std::ios::trunc);
  out << j.dump(2) << "\n";
  out.flush();
  if (!out) throw InputError(json_path + ": cannot write");
}

void AddRenderCommand(CLI::App& app) {
  auto scenario_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  CLI::App* render =
      app.add_subcommand("render", "Render a scenario's initial scene from the robot's camera (RGB and depth PNG)");
  render->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  render->add_option("--out", *out_dir, "Output directory")->required();
  render->callback([scenario_path, out_dir] {
    RenderScenario(*scenario_path, *out_dir);
    std::cerr << "rendered " << *scenario_path << " into " << *out_dir << "\n";
  });
}

}  // namespace faultline::tools
