// Probability maps (Platt scaling): the map against its closed form (and its conditioning on
// some model having failed, by hand), the fit against the
// parameters the data were drawn from (within standard errors from the Fisher information)
// and against a brute-force grid search of its own loss.
#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/isolation/calibration.h"
#include "faultline/isolation/params.h"

namespace faultline::isolation {
namespace {

double Sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

TEST(ProbabilityMap, IdentityReturnsTheScoreItself) {
  for (double p : {0.0, 1e-300, 1e-9, 0.1, 0.5, 0.7310585786300049, 1.0 - 1e-12, 1.0}) {
    EXPECT_EQ(ApplyProbabilityMap({}, p), p) << p;
  }
}

TEST(ProbabilityMap, MatchesItsClosedForm) {
  // logit(3/4) = log 3: slope 2 gives odds 9, probability 9/10.
  EXPECT_NEAR(ApplyProbabilityMap({2.0, 0.0}, 0.75), 0.9, 1e-15);
  // logit(1/2) = 0: intercept log 2 gives odds 2, probability 2/3.
  EXPECT_NEAR(ApplyProbabilityMap({0.5, std::log(2.0)}, 0.5), 2.0 / 3.0, 1e-15);
  // Saturated scores are read at the logit limit, logit(1 - 1e-6).
  EXPECT_NEAR(kMapLogitLimit, std::log((1.0 - 1e-6) / 1e-6), 1e-12);
  EXPECT_NEAR(ApplyProbabilityMap({1.0, -1.0}, 1.0), Sigmoid(kMapLogitLimit - 1.0), 1e-15);
  EXPECT_NEAR(ApplyProbabilityMap({0.5, 0.0}, 0.0), Sigmoid(-0.5 * kMapLogitLimit), 1e-18);
  EXPECT_EQ(ProbabilityMapLogit(1.0), kMapLogitLimit);
  EXPECT_EQ(ProbabilityMapLogit(-0.5), -kMapLogitLimit);  // clamped to [0, 1] first
  // Strictly increasing: a map keeps the isolator's ranking.
  double previous = -1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double q = ApplyProbabilityMap({0.6, -0.4}, 0.001 * i * (1.0 - 2e-6) + 1e-6);
    EXPECT_GT(q, previous) << i;
    previous = q;
  }
}

TEST(CalibratedProbabilities, ConditionOnAFailureOnlyWhenTheMapSaysSoAfterADetection) {
  using ::testing::DoubleNear;
  using ::testing::ElementsAre;
  using ::testing::ElementsAreArray;
  // Scores 0.5, 0.2, 0: P(some model failed) = 1 - 0.5 * 0.8 = 0.6, so 5/6, 1/3, 0.
  const std::vector<double> scores{0.5, 0.2, 0.0};
  const ProbabilityMap conditioned{1.0, 0.0, true};
  EXPECT_THAT(CalibratedProbabilities(conditioned, scores, true),
              ElementsAre(DoubleNear(5.0 / 6.0, 1e-15), DoubleNear(1.0 / 3.0, 1e-15), 0.0));
  EXPECT_THAT(ConditionOnAFailure(scores), ElementsAre(DoubleNear(5.0 / 6.0, 1e-15), DoubleNear(1.0 / 3.0, 1e-15), 0.0));
  // Without a detection there is nothing to condition on; nor when no model can have failed.
  EXPECT_THAT(CalibratedProbabilities(conditioned, scores, false), ElementsAreArray(scores));
  EXPECT_THAT(CalibratedProbabilities(conditioned, std::vector<double>{0.0, 0.0}, true), ElementsAre(0.0, 0.0));
  // A certain model: the condition holds already, nothing moves.
  EXPECT_THAT(ConditionOnAFailure(std::vector<double>{1.0, 0.3}), ElementsAre(1.0, 0.3));
  // Then the sigmoid: logit(5/6) = log 5, slope 2 gives odds 25. Unconditioned maps are the
  // sigmoid alone, entry by entry.
  EXPECT_NEAR(CalibratedProbabilities({2.0, 0.0, true}, scores, true)[0], 25.0 / 26.0, 1e-14);
  const std::vector<double> plain = CalibratedProbabilities({2.0, -0.5}, scores, true);
  for (std::size_t k = 0; k < scores.size(); ++k) EXPECT_EQ(plain[k], ApplyProbabilityMap({2.0, -0.5}, scores[k])) << k;
  // Both steps keep the order of an episode's candidates.
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> s(1 + trial % 7);
    for (double& p : s) p = u(rng);
    const std::vector<double> q = CalibratedProbabilities({0.7, -1.2, true}, s, true);
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (std::size_t j = 0; j < s.size(); ++j) {
        if (s[i] < s[j]) {
          EXPECT_LE(q[i], q[j]) << trial;
        }
      }
    }
  }
}

// Scores whose logits are uniform on [-4, 4], labels drawn from sigmoid(a logit + b).
struct Drawn {
  std::vector<double> scores;
  std::vector<int> labels;
};
Drawn Draw(double a, double b, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> logit(-4.0, 4.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawn d;
  for (int i = 0; i < n; ++i) {
    const double x = logit(rng);
    d.scores.push_back(Sigmoid(x));
    d.labels.push_back(u(rng) < Sigmoid(a * x + b) ? 1 : 0);
  }
  return d;
}

TEST(FitProbabilityMap, RecoversTheMapTheLabelsWereDrawnFrom) {
  const double a = 1.6, b = -0.7;
  const Drawn d = Draw(a, b, 20000, 20261222);
  const auto map = FitProbabilityMap(d.scores, d.labels);
  ASSERT_TRUE(map.has_value());
  // Standard errors: the inverse Fisher information at the truth, sum q(1-q) [x^2 x; x 1].
  double iaa = 0.0, iab = 0.0, ibb = 0.0;
  for (double p : d.scores) {
    const double x = std::log(p / (1.0 - p));
    const double q = Sigmoid(a * x + b);
    iaa += q * (1.0 - q) * x * x;
    iab += q * (1.0 - q) * x;
    ibb += q * (1.0 - q);
  }
  const double det = iaa * ibb - iab * iab;
  const double se_a = std::sqrt(ibb / det), se_b = std::sqrt(iaa / det);
  // Four standard errors; Platt's smoothed targets move the optimum by O(1/n) more.
  EXPECT_NEAR(map->slope, a, 4.0 * se_a + 1e-3);
  EXPECT_NEAR(map->intercept, b, 4.0 * se_b + 1e-3);
  EXPECT_LT(se_a, 0.05);  // the test can fail: the tolerance is tight
}

// No grid point of the loss is lower than the fit's, and the grid's best is next to it.
TEST(FitProbabilityMap, IsTheMinimumOfItsLossByGridSearch) {
  const std::vector<double> scores = {0.05, 0.1, 0.2, 0.3, 0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 1.0, 0.0};
  const std::vector<int> labels = {0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1, 1, 1, 0};
  const auto map = FitProbabilityMap(scores, labels);
  ASSERT_TRUE(map.has_value());
  const double fitted = ProbabilityMapLoss(*map, scores, labels);
  double best = INFINITY, best_a = 0.0, best_b = 0.0;
  for (int i = 1; i <= 400; ++i) {
    for (int j = -300; j <= 300; ++j) {
      const ProbabilityMap m{0.005 * i, 0.01 * j};
      const double loss = ProbabilityMapLoss(m, scores, labels);
      if (loss < best) best = loss, best_a = m.slope, best_b = m.intercept;
    }
  }
  EXPECT_LE(fitted, best + 1e-12);
  // The loss is within (grid step)^2 times its curvature of the optimum: a step away.
  EXPECT_NEAR(map->slope, best_a, 0.005);
  EXPECT_NEAR(map->intercept, best_b, 0.01);
}

// Scores that separate the labels still give a finite map: the smoothed targets, not 0 and
// 1, are what it fits.
TEST(FitProbabilityMap, SeparatedLabelsGiveAFiniteMap) {
  const std::vector<double> scores = {0.0, 0.01, 0.2, 0.4, 0.6, 0.9, 1.0, 1.0};
  const std::vector<int> labels = {0, 0, 0, 0, 1, 1, 1, 1};
  const auto map = FitProbabilityMap(scores, labels);
  ASSERT_TRUE(map.has_value());
  EXPECT_TRUE(std::isfinite(map->slope) && std::isfinite(map->intercept));
  EXPECT_GT(map->slope, 0.0);
  // It cannot promise more than the targets (4 + 1) / (4 + 2) and 1 / (4 + 2) in between.
  EXPECT_LT(ApplyProbabilityMap(*map, 0.6), 5.0 / 6.0 + 0.1);
}

TEST(FitProbabilityMap, RefusesWhatCannotFixARankingKeepingMap) {
  EXPECT_FALSE(FitProbabilityMap(std::vector<double>{0.2, 0.8}, std::vector<int>{1, 1}).has_value());
  EXPECT_FALSE(FitProbabilityMap(std::vector<double>{0.3, 0.3, 0.3}, std::vector<int>{1, 0, 0}).has_value());
  // Causes scored below the others: the best map would reverse the ranking.
  EXPECT_FALSE(
      FitProbabilityMap(std::vector<double>{0.9, 0.8, 0.7, 0.3, 0.2, 0.1}, std::vector<int>{0, 0, 1, 0, 1, 1}).has_value());
  EXPECT_THAT([] { FitProbabilityMap(std::vector<double>{0.5}, std::vector<int>{1, 0}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("1 scores but 2 labels")));
  EXPECT_THAT([] { FitProbabilityMap(std::vector<double>{0.5, 0.6}, std::vector<int>{1, 2}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("label 2 is not 0 or 1")));
}

TEST(ValidateParams, RefusesAMapThatWouldReverseOrLoseTheRanking) {
  IsolatorParams p;
  for (FailureType t : kAllFailureTypes) {
    const auto n = static_cast<std::size_t>(NumSymbols(t));
    p.models[static_cast<std::size_t>(t)].cpt_success.assign(n, 1.0 / static_cast<double>(n));
    p.models[static_cast<std::size_t>(t)].cpt_failure.assign(n, 1.0 / static_cast<double>(n));
  }
  EXPECT_NO_THROW(ValidateParams(p));
  p.probability_maps.flat.slope = -1.0;
  EXPECT_THAT([&] { ValidateParams(p); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                              ::testing::HasSubstr("probability_maps.flat.slope: must be positive")));
  p.probability_maps.flat = {1.0, NAN};
  EXPECT_THAT([&] { ValidateParams(p); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                              ::testing::HasSubstr("probability_maps.flat.intercept: must be finite")));
}

}  // namespace
}  // namespace faultline::isolation
