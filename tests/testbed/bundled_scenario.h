#pragma once
// A bundled scenario with its robot model, for the tests that step sim::Episode directly.
#include <string>
#include <utility>

#include "faultline/robots/robot_model.h"
#include "faultline/sim/world_config.h"
#include "faultline/testbed/scenario_loader.h"
#include "test_paths.h"

namespace faultline::testing {

struct LoadedScenario {
  sim::Scenario scenario;
  robots::RobotModel robot;
};

/// scenarios/<name>.yaml (the simulator's part of it) and its URDF.
inline LoadedScenario LoadBundledScenario(const std::string& name) {
  sim::Scenario s = testbed::LoadScenario(SourcePath("scenarios/" + name + ".yaml"));
  robots::RobotModel r = robots::LoadRobotModel(s.world.robot.urdf_path);
  return {std::move(s), std::move(r)};
}

}  // namespace faultline::testing
