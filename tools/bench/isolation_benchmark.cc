// Google Benchmark of the isolator's hot paths:
//  - Update: one perception tick with 20 parallel failure models active
//    (17 Vision(o) + Gripper + Localization + ExternalEvent), 17 objects in view;
//  - Viterbi over 1000 steps of a 4-state, 5-symbol discrete HMM;
//  - Isolate: upper-level labelling of 20 models after a 10-action plan.
// Run: build/default/tools/isolation_benchmark --benchmark_min_time=0.5
#include <random>

#include <benchmark/benchmark.h>

#include "faultline/isolation/hmm.h"
#include "faultline/isolation/isolator.h"

namespace fi = faultline::isolation;

namespace {

constexpr int kObjects = 17;

fi::IsolatorParams BenchParams() {
  fi::IsolatorParams p;
  std::vector<fi::Relation> all;
  for (int o = 0; o < kObjects; ++o) all.push_back({fi::FailureType::kVision, o});
  all.push_back({fi::FailureType::kGripper, -1});
  all.push_back({fi::FailureType::kLocalization, -1});
  all.push_back({fi::FailureType::kExternal, -1});
  p.relations["scan"] = all;
  for (fi::FailureType t : fi::kAllFailureTypes) {
    const int m = fi::NumSymbols(t);
    auto& params = p.models[static_cast<std::size_t>(t)];
    params.cpt_success.assign(static_cast<std::size_t>(m), 1.0 / m);
    params.cpt_failure.assign(static_cast<std::size_t>(m), 1.0 / m);
  }
  return p;
}

std::vector<std::string> ObjectNames() {
  std::vector<std::string> names;
  for (int o = 0; o < kObjects; ++o) names.push_back("obj" + std::to_string(o));
  return names;
}

void Scene(fi::Observation* obs, fi::Expectation* expect) {
  for (int o = 0; o < kObjects; ++o) {
    const Eigen::Vector3d p(1.0 + 0.1 * o, 0.2 * (o % 3), 0.025);
    expect->objects.push_back({o, p, true, true});
    // Every third object is displaced, so all feature branches run.
    obs->objects.push_back({o, p + Eigen::Vector3d(o % 3 == 0 ? 0.2 : 0.0, 0.0, 0.0), 0.9, true, true, std::nullopt});
  }
  obs->segments.push_back({Eigen::Vector3d(3.0, 0.0, 0.025), Eigen::Vector3d::Constant(0.05), 100, {}, {}});
  expect->holding = 0;
  obs->handempty = false;
  obs->holding = 0;
  obs->grip_force_N = 8.0;
}

void BM_UpdateTick20Models(benchmark::State& st) {
  const fi::IsolatorModel model(BenchParams(), ObjectNames(), 1 << 20);
  fi::IsolatorState state(model);
  std::vector<int> args(kObjects);
  for (int o = 0; o < kObjects; ++o) args[static_cast<std::size_t>(o)] = o;
  fi::BeginAction(model, 0, "scan", args, 0.0, &state);
  fi::Observation obs;
  fi::Expectation expect;
  Scene(&obs, &expect);
  for (auto _ : st) {
    obs.time_s += 0.1;
    fi::Update(model, obs, expect, &state);
    benchmark::ClobberMemory();
  }
  st.counters["models"] = static_cast<double>(state.active().size());
}
BENCHMARK(BM_UpdateTick20Models);

void BM_Viterbi1000(benchmark::State& st) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  auto stochastic = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) m(i, j) = u(rng);
      m.row(i) /= m.row(i).sum();
    }
    return m;
  };
  const fi::DiscreteHmm hmm(stochastic(1, 4).transpose(), stochastic(4, 4), stochastic(4, 5));
  std::vector<int> obs(1000);
  for (int& y : obs) y = static_cast<int>(rng() % 5);
  for (auto _ : st) benchmark::DoNotOptimize(fi::Viterbi(hmm, obs));
}
BENCHMARK(BM_Viterbi1000);

void BM_Isolate20ModelsTenActions(benchmark::State& st) {
  const fi::IsolatorModel model(BenchParams(), ObjectNames());
  fi::IsolatorState state(model);
  std::vector<int> args(kObjects);
  for (int o = 0; o < kObjects; ++o) args[static_cast<std::size_t>(o)] = o;
  fi::Observation obs;
  fi::Expectation expect;
  Scene(&obs, &expect);
  for (int a = 0; a < 10; ++a) {
    fi::BeginAction(model, a, "scan", args, a, &state);
    for (int t = 0; t < 20; ++t) fi::Update(model, obs, expect, &state);
    fi::EndAction(model, a + 1.0, &state);
  }
  for (auto _ : st) benchmark::DoNotOptimize(fi::Isolate(model, state, fi::VerticalMode::kExact));
}
BENCHMARK(BM_Isolate20ModelsTenActions);

}  // namespace

BENCHMARK_MAIN();
