// The baselines scored beside the HHMM: the flat HMM equals a plain DiscreteHmm
// run on the concatenated related ticks (independent implementation in hmm.h),
// and with an evidence weight, enumeration over paths (brute_force.h);
// the relation-only baseline names every model related to the failed action.
#include <cmath>
#include <random>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "brute_force.h"
#include "faultline/isolation/hmm.h"
#include "faultline/isolation/isolator.h"

namespace faultline::isolation {
namespace {

IsolatorParams GripperOnly(std::mt19937_64& rng) {
  IsolatorParams p;
  p.relations["grip"] = {Relation{FailureType::kGripper, -1}};
  p.relations["look"] = {Relation{FailureType::kVision, 0}, Relation{FailureType::kExternal, -1}};
  p.relations["idle"] = {};
  p.flat_ticks_per_action = 7.0;
  for (FailureType t : kAllFailureTypes) {
    auto& m = p.models[static_cast<std::size_t>(t)];
    m.prior_failure = testing::UniformIn(rng, 0.05, 0.5);
    m.onset = testing::UniformIn(rng, 0.05, 0.5);
    m.recovery = testing::UniformIn(rng, 0.05, 0.5);
    m.cpt_success = testing::RandomDistribution(rng, NumSymbols(t), 0.0);
    m.cpt_failure = testing::RandomDistribution(rng, NumSymbols(t), 0.0);
  }
  return p;
}

// The flat baseline's gripper chain as the isolator defines it: per-tick onset and recovery
// = the per-action rates / flat_ticks_per_action, emissions P(y | x)^evidence_weight (not
// normalised unless the weight is 1).
std::pair<Eigen::Matrix2d, Eigen::MatrixXd> FlatChain(const IsolatorParams& p) {
  const auto& m = p.models[static_cast<std::size_t>(FailureType::kGripper)];
  const double on = m.onset / p.flat_ticks_per_action;
  const double off = m.recovery / p.flat_ticks_per_action;
  Eigen::Matrix2d trans;
  trans << 1 - on, on, off, 1 - off;
  Eigen::MatrixXd emit(2, kNumGripperSymbols);
  for (int y = 0; y < kNumGripperSymbols; ++y) {
    emit(0, y) = std::pow(m.cpt_success[static_cast<std::size_t>(y)], m.evidence_weight);
    emit(1, y) = std::pow(m.cpt_failure[static_cast<std::size_t>(y)], m.evidence_weight);
  }
  return {trans, emit};
}

TEST(FlatBaseline, EqualsDiscreteHmmFilteringOverRelatedTicks) {
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 200; ++trial) {
    const IsolatorParams p = GripperOnly(rng);
    const IsolatorModel model(p, {"box"});
    IsolatorState state(model);
    std::vector<int> symbols;  // gripper symbols of related ticks only
    const int actions = 1 + testing::UniformInt(rng, 4);
    for (int a = 0; a < actions; ++a) {
      const bool related = testing::UniformInt(rng, 3) != 0;
      BeginAction(model, a, related ? "grip" : "idle", {}, a, &state);
      const int ticks = testing::UniformInt(rng, 5);
      for (int t = 0; t < ticks; ++t) {
        const int y = testing::UniformInt(rng, kNumGripperSymbols);
        Observation obs;
        Expectation expect;
        testing::GripperTick(y, p.features, a + 0.1 * t, &obs, &expect);
        Update(model, obs, expect, &state);
        if (related) symbols.push_back(y);
      }
      EndAction(model, a + 1.0, &state);
    }
    const IsolationResult r = IsolateFlat(model, state);
    if (symbols.empty()) {
      EXPECT_TRUE(r.beliefs.empty());
      continue;
    }
    const auto& m = p.models[static_cast<std::size_t>(FailureType::kGripper)];
    const auto [trans, emit] = FlatChain(p);
    const DiscreteHmm hmm(Eigen::Vector2d(1 - m.prior_failure, m.prior_failure), trans, emit);
    const PosteriorResult fb = ForwardBackward(hmm, symbols);
    ASSERT_EQ(r.beliefs.size(), 1u);
    // Both are log-space sums over <= 20 ticks: agreement to ~1e-14; 1e-12 is ample.
    EXPECT_NEAR(r.beliefs[0].probability, fb.posteriors(fb.posteriors.rows() - 1, 1), 1e-12);
    EXPECT_NEAR(r.beliefs[0].log_evidence, fb.log_likelihood, 1e-12 * std::max(1.0, -fb.log_likelihood));
    EXPECT_EQ(r.beliefs[0].isolated, r.beliefs[0].probability >= p.threshold);
  }
}

TEST(FlatBaseline, TemperedEmissionsEqualEnumerationOverPaths) {
  // With evidence weight w the flat HMM's tick emissions are P(y | x)^w (not
  // normalised, so not a DiscreteHmm): checked against the sum over all 2^T latent
  // paths of the same chain with emission matrix P(y | x)^w.
  std::mt19937_64 rng(2025);
  for (int trial = 0; trial < 100; ++trial) {
    IsolatorParams p = GripperOnly(rng);
    auto& m = p.models[static_cast<std::size_t>(FailureType::kGripper)];
    m.evidence_weight = 1.0 - testing::Uniform01(rng);  // (0, 1]
    const IsolatorModel model(p, {"box"});
    IsolatorState state(model);
    std::vector<int> symbols;
    BeginAction(model, 0, "grip", {}, 0.0, &state);
    for (int t = 1 + testing::UniformInt(rng, 12); t > 0; --t) {
      const int y = testing::UniformInt(rng, kNumGripperSymbols);
      Observation obs;
      Expectation expect;
      testing::GripperTick(y, p.features, 0.1 * static_cast<double>(symbols.size()), &obs, &expect);
      Update(model, obs, expect, &state);
      symbols.push_back(y);
    }
    EndAction(model, 2.0, &state);
    const auto [trans, emit] = FlatChain(p);
    const testing::HmmEnumeration truth =
        testing::EnumerateHmm(Eigen::Vector2d(1 - m.prior_failure, m.prior_failure), trans, emit, symbols);
    const IsolationResult r = IsolateFlat(model, state);
    ASSERT_EQ(r.beliefs.size(), 1u);
    // <= 2^12 linear-space products of <= 24 factors: relative error <= (2^12 + 24)
    // eps ~ 1e-12 (naive summation bound); 1e-11 leaves a margin.
    const auto T = static_cast<Eigen::Index>(symbols.size());
    EXPECT_NEAR(r.beliefs[0].probability, truth.marginals(T - 1, 1), 1e-11) << "trial " << trial;
    EXPECT_NEAR(r.beliefs[0].log_evidence, std::log(truth.total),
                1e-11 * std::max(1.0, -std::log(truth.total)))
        << "trial " << trial;
  }
}

TEST(FlatBaseline, AutoregressiveEmissionsEqualEnumerationOverPaths) {
  // Autoregressive emissions: a tick's factor is P(y_t | y_t-1, r, x_t)^w when the previous
  // tick belongs to the same action (r the class of the run it ends: one class, or runs of
  // 1, 2-3 and 4 or more ticks), P(y_t | x_t)^w at an action's first tick. Checked against
  // the sum over all 2^T latent paths of the flat chain, over three actions.
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 100; ++trial) {
    IsolatorParams p = GripperOnly(rng);
    p.emissions = EmissionModel::kAutoregressive;
    if (trial % 2 == 1) p.run_bins = {1, 2, 4};
    for (FailureModelParams& mt : p.models) {
      const int n = static_cast<int>(mt.cpt_success.size());
      for (auto* table : {&mt.next_success, &mt.next_failure}) {
        table->clear();
        for (std::size_t r = 0; r < p.run_bins.size() * static_cast<std::size_t>(n); ++r) {
          table->push_back(testing::RandomDistribution(rng, n, 0.0));
        }
      }
    }
    auto& m = p.models[static_cast<std::size_t>(FailureType::kGripper)];
    m.evidence_weight = 1.0 - testing::Uniform01(rng);  // (0, 1]
    const IsolatorModel model(p, {"box"});
    IsolatorState state(model);
    // Every tick; its action's previous symbol (or -1) and that symbol's run so far.
    std::vector<int> symbols, previous, run;
    for (int a = 0; a < 3; ++a) {
      BeginAction(model, a, "grip", {}, a, &state);
      int length = 0;  // of the run the latest tick ends
      for (int t = 0, ticks = 1 + testing::UniformInt(rng, 5); t < ticks; ++t) {
        // Half the ticks repeat the previous one's symbol, for runs of every class.
        const bool repeat = t > 0 && testing::UniformInt(rng, 2) == 1;
        const int y = repeat ? symbols.back() : testing::UniformInt(rng, kNumGripperSymbols);
        Observation obs;
        Expectation expect;
        testing::GripperTick(y, p.features, a + 0.1 * t, &obs, &expect);
        Update(model, obs, expect, &state);
        previous.push_back(t == 0 ? -1 : symbols.back());
        run.push_back(length);
        length = t > 0 && y == symbols.back() ? length + 1 : 1;
        symbols.push_back(y);
      }
      EndAction(model, a + 1.0, &state);
    }
    // Not a structured binding: clang 14 (the asan preset) cannot capture one in a lambda.
    const std::pair<Eigen::Matrix2d, Eigen::MatrixXd> chain = FlatChain(p);
    const Eigen::Matrix2d& trans = chain.first;
    const Eigen::MatrixXd& emit = chain.second;  // the first ticks' factors
    auto factor = [&](int x, std::size_t t) {
      const auto y = static_cast<std::size_t>(symbols[t]);
      if (previous[t] < 0) return emit(x, symbols[t]);
      const std::size_t r = p.run_bins.size() == 1 ? 0 : run[t] >= 4 ? 2 : run[t] >= 2 ? 1 : 0;
      const auto& row = (x == kFailure ? m.next_failure : m.next_success)[r * kNumGripperSymbols +
                                                                          static_cast<std::size_t>(previous[t])];
      return std::pow(row[y], m.evidence_weight);
    };
    double total = 0.0, end_f = 0.0;
    testing::ForEachPath(2, static_cast<int>(symbols.size()), [&](const std::vector<int>& x) {
      double q = (x[0] == kFailure ? m.prior_failure : 1 - m.prior_failure) * factor(x[0], 0);
      for (std::size_t t = 1; t < x.size(); ++t) q *= trans(x[t - 1], x[t]) * factor(x[t], t);
      total += q;
      if (x.back() == kFailure) end_f += q;
    });
    const IsolationResult r = IsolateFlat(model, state);
    ASSERT_EQ(r.beliefs.size(), 1u);
    // <= 2^12 linear-space products of <= 24 factors, as above.
    EXPECT_NEAR(r.beliefs[0].probability, end_f / total, 1e-11) << "trial " << trial;
    EXPECT_NEAR(r.beliefs[0].log_evidence, std::log(total), 1e-11 * std::max(1.0, -std::log(total)))
        << "trial " << trial;
  }
}

TEST(RelationOnlyBaseline, NamesEveryModelOfTheLastEndedActionUniformly) {
  std::mt19937_64 rng(5);
  const IsolatorModel model(GripperOnly(rng), {"box"});
  IsolatorState state(model);
  BeginAction(model, 0, "grip", {}, 0.0, &state);
  EndAction(model, 1.0, &state);
  const int box[] = {0};
  BeginAction(model, 1, "look", box, 1.0, &state);
  EndAction(model, 2.0, &state);
  const IsolationResult r = IsolateRelationOnly(model, state);
  std::vector<std::string> names;
  for (const ModelBelief& b : r.candidates) {
    names.push_back(b.name);
    EXPECT_DOUBLE_EQ(b.probability, 0.5);
  }
  EXPECT_THAT(names, ::testing::ElementsAre("Vision(box)", "ExternalEvent"));
}

}  // namespace
}  // namespace faultline::isolation
