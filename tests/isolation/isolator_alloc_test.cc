// The per-tick Update allocates nothing. This executable replaces the global
// operator new/delete with counting versions, so it is kept apart from the other
// suites.
#include <array>
#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "faultline/isolation/isolator.h"

// The replacements below pair malloc/aligned_alloc with free by design; GCC's
// -Wmismatched-new-delete sees free() of an operator-new pointer once inlined.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {

std::atomic<long> g_allocations{0};
std::atomic<long> g_deallocations{0};
std::atomic<bool> g_counting{false};

void* CountedAlloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}

void* CountedAlignedAlloc(std::size_t n, std::align_val_t al) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  const std::size_t size = ((n == 0 ? 1 : n) + a - 1) / a * a;  // aligned_alloc needs a multiple
  return std::aligned_alloc(a, size);
}

void CountedFree(void* p) noexcept {
  if (p != nullptr && g_counting.load(std::memory_order_relaxed)) {
    g_deallocations.fetch_add(1, std::memory_order_relaxed);
  }
  std::free(p);
}

}  // namespace

void* operator new(std::size_t n) {
  if (void* p = CountedAlloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = CountedAlloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return CountedAlloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return CountedAlloc(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  if (void* p = CountedAlignedAlloc(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) {
  if (void* p = CountedAlignedAlloc(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return CountedAlignedAlloc(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return CountedAlignedAlloc(n, al);
}
void operator delete(void* p) noexcept { CountedFree(p); }
void operator delete[](void* p) noexcept { CountedFree(p); }
void operator delete(void* p, std::size_t) noexcept { CountedFree(p); }
void operator delete[](void* p, std::size_t) noexcept { CountedFree(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { CountedFree(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { CountedFree(p); }
void operator delete(void* p, std::align_val_t) noexcept { CountedFree(p); }
void operator delete[](void* p, std::align_val_t) noexcept { CountedFree(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { CountedFree(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { CountedFree(p); }

namespace faultline::isolation {
namespace {

static_assert(noexcept(Update(std::declval<const IsolatorModel&>(), std::declval<const Observation&>(),
                              std::declval<const Expectation&>(), std::declval<IsolatorState*>())),
              "the per-tick Update must be noexcept");

constexpr int kNumObjects = 17;  // 17 Vision(o) + Gripper + Localization + External = 20

IsolatorParams ScanParams(EmissionModel emissions) {
  IsolatorParams p;
  p.emissions = emissions;
  std::vector<Relation>& scan = p.relations["scan"];
  for (int o = 0; o < kNumObjects; ++o) scan.push_back({FailureType::kVision, o});
  scan.push_back({FailureType::kGripper, -1});
  scan.push_back({FailureType::kLocalization, -1});
  scan.push_back({FailureType::kExternal, -1});
  for (FailureType t : kAllFailureTypes) {
    FailureModelParams& m = p.models[static_cast<std::size_t>(t)];
    const int n = NumSymbols(t);
    // Unequal CPTs so every branch of the update does arithmetic.
    for (int k = 0; k < n; ++k) {
      m.cpt_success.push_back(static_cast<double>(k + 1));
      m.cpt_failure.push_back(static_cast<double>(n - k));
    }
    const double sum = n * (n + 1) / 2.0;  // both are permutations of 1..n
    for (double& v : m.cpt_success) v /= sum;
    for (double& v : m.cpt_failure) v /= sum;
    if (emissions == EmissionModel::kAutoregressive) {
      // Rows of the next-symbol tables: the CPTs, swapped for every other previous symbol.
      for (int k = 0; k < n; ++k) {
        m.next_success.push_back(k % 2 == 0 ? m.cpt_success : m.cpt_failure);
        m.next_failure.push_back(k % 2 == 0 ? m.cpt_failure : m.cpt_success);
      }
    }
  }
  return p;
}

// Two alternating ticks with different symbols for most instances: everything in
// place and held, versus displaced/missing objects, a segment and an empty hand.
std::pair<Observation, Expectation> Tick(bool disturbed, double time_s) {
  Observation obs;
  Expectation expect;
  obs.time_s = time_s;
  expect.holding = 0;
  for (int o = 0; o < kNumObjects; ++o) {
    ExpectedObject e;
    e.object = o;
    e.p_W = Eigen::Vector3d(0.1 * o, 0.0, 0.0);
    expect.objects.push_back(e);
    if (disturbed && o % 3 == 0) continue;  // missing
    ObjectPercept d;
    d.object = o;
    d.p_W = e.p_W + (disturbed && o % 3 == 1 ? Eigen::Vector3d(0.2, 0.0, 0.0) : Eigen::Vector3d::Zero());
    d.score = 0.9;
    obs.objects.push_back(d);
  }
  if (disturbed) {
    SegmentPercept s;
    s.p_W = Eigen::Vector3d(0.3, 0.0, 0.0);
    s.num_points = 50;
    obs.segments.push_back(s);
  } else {
    obs.handempty = false;
    obs.holding = 0;
    obs.grip_force_N = 5.0;
  }
  return {obs, expect};
}

TEST(IsolatorAllocationCounter, CounterSeesAllocations) {
  // The counter itself works (explicit operator calls cannot be elided).
  g_allocations = 0;
  g_counting = true;
  void* p = ::operator new(16);
  ::operator delete(p);
  std::vector<int> v(100);
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 2);
}

class IsolatorAllocation : public ::testing::TestWithParam<EmissionModel> {};

TEST_P(IsolatorAllocation, UpdateAllocatesNothingWithTwentyParallelInstances) {
  std::vector<std::string> names;
  for (int o = 0; o < kNumObjects; ++o) names.push_back("object_" + std::to_string(o));
  const IsolatorModel model(ScanParams(GetParam()), names);
  ASSERT_EQ(model.num_instances(), 20);
  IsolatorState state(model);
  std::vector<int> args;
  for (int o = 0; o < kNumObjects; ++o) args.push_back(o);
  BeginPlan(model, &state);
  BeginAction(model, 0, "scan", args, 0.0, &state);
  ASSERT_EQ(state.active().size(), 20u);
  const auto calm = Tick(false, 0.0);
  const auto disturbed = Tick(true, 0.0);

  constexpr int kTicks = 10000;
  g_allocations = 0;
  g_deallocations = 0;
  g_counting = true;
  for (int t = 0; t < kTicks; ++t) {
    const auto& tick = (t / 7) % 2 == 0 ? calm : disturbed;  // runs of each, both orders
    Update(model, tick.first, tick.second, &state);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(g_deallocations.load(), 0);

  // The ticks were really processed by every instance.
  for (const InstanceState& s : state.instances()) {
    ASSERT_EQ(s.nodes.size(), 1u);
    EXPECT_EQ(s.nodes.back().num_ticks, kTicks);
  }

  // The same from precomputed symbols.
  std::array<int, 20> symbols{};
  g_allocations = 0;
  g_counting = true;
  for (int t = 0; t < kTicks; ++t) {
    for (std::size_t k = 0; k < symbols.size(); ++k) symbols[k] = (t / 7 + static_cast<int>(k)) % 2 + 1;
    UpdateSymbols(model, symbols, 0.0, &state);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(state.instances().front().nodes.back().num_ticks, 2 * kTicks);
  EndAction(model, 1.0, &state);
}

INSTANTIATE_TEST_SUITE_P(Emissions, IsolatorAllocation,
                         ::testing::Values(EmissionModel::kIndependent, EmissionModel::kAutoregressive),
                         [](const auto& param) { return std::string(EmissionModelKey(param.param)); });

}  // namespace
}  // namespace faultline::isolation
