// Physics stepping of the transport scene without rendering: the robot carrying the
// box through the scenario. Reports the real-time factor (simulated seconds per
// wall-clock second) as the counter `rtf`.
#include <string>

#include <benchmark/benchmark.h>

#include "faultline/robots/robot_model.h"
#include "faultline/sim/episode.h"
#include "faultline/common/data_paths.h"
#include "faultline/testbed/scenario_loader.h"

namespace {

std::string TransportScenario() { return faultline::common::BundledDataDir() + "/scenarios/transport.yaml"; }

// A whole episode: world construction plus every controller and physics step.
void BM_TransportEpisode(benchmark::State& state) {
  const faultline::sim::Scenario scenario = faultline::testbed::LoadScenario(TransportScenario());
  const faultline::robots::RobotModel robot = faultline::robots::LoadRobotModel(scenario.world.robot.urdf_path);
  double simulated_s = 0.0;
  for (auto _ : state) {
    const auto result = faultline::sim::RunEpisode(scenario, robot, scenario.seed);
    simulated_s += result.sim_time_s;
    benchmark::DoNotOptimize(result.status);
  }
  state.counters["rtf"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TransportEpisode)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Bare world stepping with the robot holding still (no controller, no IK).
void BM_TransportWorldStep(benchmark::State& state) {
  const faultline::sim::Scenario scenario = faultline::testbed::LoadScenario(TransportScenario());
  const faultline::robots::RobotModel robot = faultline::robots::LoadRobotModel(scenario.world.robot.urdf_path);
  faultline::sim::World world(scenario.world, robot);
  for (auto _ : state) world.Step();
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(state.iterations()) * world.dt_s(),
                                             benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TransportWorldStep)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
