// Milliseconds per 640x480 RGB-D frame: the robot's view of the ground, a table and the
// bundled objects, rendered by OSMesa llvmpipe on the calling thread (LP_NUM_THREADS=0), with and
// without the depth noise model. Goal (issue 4): at most 5 ms per frame.
#include <benchmark/benchmark.h>

#include "faultline/sim/camera.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/testbed/reference_scenes.h"
#include "faultline/testbed/senses.h"

namespace {

using namespace faultline;

sim::RenderScene BenchmarkScene() {
  return testbed::MakeScene({{0, 0.75, -0.15, 0.3, 0.0},
                             {1, 0.85, 0.05, 1.1, 0.0},
                             {2, testbed::kTableX - 0.1, 0.1, 0.0, testbed::kTableTopZ},
                             {3, 0.95, -0.2, 0.0, 0.0}},
                            /*with_table=*/true);
}

void BM_RenderVga(benchmark::State& state) {
  sim::Camera camera(testbed::CameraParamsVga());
  const sim::RenderScene scene = BenchmarkScene();
  sim::CameraFrame frame;
  for (auto _ : state) {
    camera.Render(scene, testbed::X_RC(), &frame);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
}
// Process CPU time: llvmpipe would rasterise on threads of its own if LP_NUM_THREADS asked for them.
BENCHMARK(BM_RenderVga)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_RenderVgaWithDepthNoise(benchmark::State& state) {
  sim::Camera camera(testbed::CameraParamsVga());
  const sim::RenderScene scene = BenchmarkScene();
  const sim::DepthNoiseParams noise;
  sim::CameraFrame frame;
  sim::DepthNoiseWorkspace workspace;
  std::uint64_t tick = 0;
  for (auto _ : state) {
    camera.Render(scene, testbed::X_RC(), &frame);
    sim::ApplyDepthNoise(noise, ++tick, &frame, &workspace);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
}
BENCHMARK(BM_RenderVgaWithDepthNoise)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The noise model alone on a frame where every pixel returns (the camera looking down at
// the floor, as during a pick-up): its worst case per frame.
void BM_DepthNoiseEveryPixelReturns(benchmark::State& state) {
  sim::CameraFrame clean;
  clean.width = 640;
  clean.height = 480;
  clean.intrinsics = sim::IntrinsicsFromParams(testbed::CameraParamsVga());
  clean.depth_m.assign(static_cast<std::size_t>(clean.width) * clean.height, 0.0f);
  for (int r = 0; r < clean.height; ++r) {
    for (int c = 0; c < clean.width; ++c) {
      clean.depth_m[static_cast<std::size_t>(r) * clean.width + c] = 0.8f + 0.001f * static_cast<float>(r);
    }
  }
  const sim::DepthNoiseParams noise;
  sim::CameraFrame frame = clean;
  sim::DepthNoiseWorkspace workspace;
  std::uint64_t tick = 0;
  for (auto _ : state) {
    frame.depth_m = clean.depth_m;
    sim::ApplyDepthNoise(noise, ++tick, &frame, &workspace);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
}
BENCHMARK(BM_DepthNoiseEveryPixelReturns)->Unit(benchmark::kMillisecond);

}  // namespace
