// `faultline render SCENARIO.yaml --out DIR`: the scenario's initial scene from the robot's
// camera, off-screen (testbed/scenario_runs.h: RenderInitialScene).
#include <iostream>
#include <memory>

#include "commands.h"
#include "output_paths.h"
#include "faultline/testbed/scenario_runs.h"

namespace faultline::cli {

void AddRenderCommand(CLI::App& app) {
  auto scenario_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  CLI::App* render =
      app.add_subcommand("render", "Render a scenario's initial scene from the robot's camera (RGB and depth PNG)");
  render->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  render->add_option("--out", *out_dir, "Output directory")->required()->check(OutputDirectory());
  render->callback([scenario_path, out_dir] {
    testbed::RenderInitialScene(*scenario_path, *out_dir);
    std::cerr << "rendered " << *scenario_path << " into " << *out_dir << "\n";
  });
}

}  // namespace faultline::cli
