// Fuzz target: the scenario file reader (testbed::LoadScenarioFromString), with the URDF
// it names (robots::LoadRobotModel, for the robot's footprint) and the sections it hands
// to the simulator's, perception's and the monitor's validators.
//
// Boundary: the reader and every check made before a world exists. What happens after
// (sim::World builds the Bullet multibody from the URDF and wires the robot's joints and
// links by name, the OSMesa camera is created) needs the simulator and is not fuzzed.
// Relative URDF paths resolve against scenarios/faults/, where the bundled fault scenarios
// live (the corpus' copies of scenarios/*.yaml name the URDF from there).
#include <cstdlib>
#include <string>

#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/isolation/strict_yaml.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/sim/fault_spec.h"
#include "faultline/sim/world_config.h"
#include "faultline/testbed/monitor.h"
#include "faultline/testbed/scenario_loader.h"
#include "fuzz_targets.h"

namespace faultline::fuzz {

int ScenarioYamlInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  testbed::Scenario s;
  try {
    s = testbed::LoadScenarioFromString(text, "fuzz.yaml", FAULTLINE_SOURCE_DIR "/scenarios/faults");
  } catch (const yaml::YamlError&) {
    return 0;  // the documented refusal
  } catch (const robots::UrdfError&) {
    return 0;  // the URDF the scenario names is bad (documented in scenario_runs.h)
  }
  // An accepted scenario passes every check sim::Episode makes before it builds a world
  // (a throw here is an uncaught exception: the reader let through what the simulator
  // refuses) ...
  const int num_objects = static_cast<int>(s.world.objects.size());
  const int plan_size = static_cast<int>(s.plan.size());
  for (const sim::FaultSpec& f : s.faults) sim::ValidateFault(f, num_objects, plan_size);
  sim::ValidateNavigationParams(s.navigation);
  sim::ValidateManipulationParams(s.manipulation);
  sim::ValidateSuccessCheckParams(s.success_checks);
  sim::ValidateJointServoParams(s.world.servo);
  sim::ValidateDepthNoiseParams(s.depth_noise);
  s.perception.Validate();
  testbed::ValidateMonitorParams(s.monitor);
  // ... its plan names objects and locations that exist ...
  for (const sim::ActionCall& call : s.plan) {
    if (call.type == sim::ActionType::kMoveToLoc ? s.locations.count(call.location) != 1 : call.objects.empty()) {
      std::abort();
    }
    for (int o : call.objects) {
      if (o < 0 || o >= num_objects) std::abort();
    }
    (void)sim::ActionText(s, call);
  }
  // ... and the bundled parameters either fit it or say why (InputError).
  static const isolation::IsolatorParams params =
      isolation::LoadParamsFile(FAULTLINE_SOURCE_DIR "/scenarios/params/default.yaml");
  try {
    testbed::CheckParamsFitScenario(params, s);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace faultline::fuzz

#ifndef FAULTLINE_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return faultline::fuzz::ScenarioYamlInput(data, size);
}
#endif
