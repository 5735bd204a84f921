// Milliseconds per perception tick (cloud, planes, segmentation, detection, predicates) on a
// noisy 640x480 frame of the bundled objects, single-threaded. Goal (issue 4): at most
// 10 ms per tick.
#include <benchmark/benchmark.h>

#include "faultline/perception/perception.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/testbed/reference_scenes.h"
#include "faultline/testbed/senses.h"

namespace {

using namespace faultline;

void PerceiveScene(benchmark::State& state, bool with_table) {
  sim::Camera camera(testbed::CameraParamsVga());
  const perception::Perception perception(testbed::BundledObjectModels(&camera));
  std::vector<testbed::Placement> layout = {{0, 0.75, -0.15, 0.3, 0.0},
                                            {1, 0.85, 0.05, 1.1, 0.0},
                                            {3, 0.95, -0.2, 0.0, 0.0}};
  layout.push_back(with_table ? testbed::Placement{2, testbed::kTableX - 0.1, 0.1, 0.0,
                                                   testbed::kTableTopZ}
                              : testbed::Placement{2, 1.2, 0.2, 0.0, 0.0});
  sim::CameraFrame rendered = camera.Render(testbed::MakeScene(layout, with_table), testbed::X_RC());
  sim::ApplyDepthNoise(sim::DepthNoiseParams{}, 1, &rendered);
  const perception::RgbdFrame frame =
      testbed::ToPerceptionFrame(rendered, Eigen::Isometry3d::Identity());
  perception::PerceptionWorkspace workspace;
  std::uint64_t tick = 0;
  for (auto _ : state) {
    const isolation::Observation obs =
        perception.Perceive(frame, Eigen::Isometry3d::Identity(), {}, ++tick, &workspace);
    benchmark::DoNotOptimize(obs.objects.data());
  }
}

void BM_PerceiveGroundScene(benchmark::State& state) { PerceiveScene(state, false); }
BENCHMARK(BM_PerceiveGroundScene)->Unit(benchmark::kMillisecond);

void BM_PerceiveTableScene(benchmark::State& state) { PerceiveScene(state, true); }
BENCHMARK(BM_PerceiveTableScene)->Unit(benchmark::kMillisecond);

}  // namespace
