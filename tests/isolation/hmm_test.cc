// DiscreteHmm and its algorithms against brute-force enumeration of every latent
// path, an independent scaled linear-space forward-backward for long sequences,
// and EM's guarantees for Baum-Welch.
#include "faultline/isolation/hmm.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "brute_force.h"
#include "faultline/isolation/log_math.h"

namespace faultline::isolation {
namespace {

using ::testing::HasSubstr;
using testing::EnumerateHmm;
using testing::kEps;
using testing::RandomStochastic;
using testing::UniformInt;

struct RandomCase {
  Eigen::VectorXd start;
  Eigen::MatrixXd trans, emit;
  std::vector<int> obs;
};

// N in 1..3, M in 1..4, T in 1..7; each entry is an exact 0 with probability
// zero_prob (some sequences are then impossible, which is checked too).
RandomCase MakeRandomCase(std::mt19937_64& rng, double zero_prob) {
  RandomCase c;
  const int n = 1 + UniformInt(rng, 3);
  const int m = 1 + UniformInt(rng, 4);
  const int T = 1 + UniformInt(rng, 7);
  c.start = RandomStochastic(rng, 1, n, zero_prob).row(0).transpose();
  c.trans = RandomStochastic(rng, n, n, zero_prob);
  c.emit = RandomStochastic(rng, n, m, zero_prob);
  for (int t = 0; t < T; ++t) c.obs.push_back(UniformInt(rng, m));
  return c;
}

constexpr int kNumRandomModels = 300;

// Tolerance on log values: the brute force sums at most 3^7 = 2187 products of
// 14 factors in linear space (relative error <= (2187 + 14) eps ~ 5e-13, i.e. an
// absolute error of 5e-13 on the log); the library's log-space recursion has T*N
// LogAdds, each with absolute error ~ eps * |log value|. Both are far inside
// 1e-9 * max(1, |log value|) (relative, with an absolute floor where the log
// likelihood is ~0, e.g. M = 1 where it is exactly 0).
double LogTolerance(double log_value) { return 1e-9 * std::max(1.0, std::abs(log_value)); }

TEST(HmmBruteForce, LogLikelihoodIsLogOfSumOverAllPaths) {
  std::mt19937_64 rng(1001);
  int impossible = 0;
  for (int k = 0; k < kNumRandomModels; ++k) {
    const RandomCase c = MakeRandomCase(rng, 0.25);
    const DiscreteHmm hmm(c.start, c.trans, c.emit);
    const auto truth = EnumerateHmm(c.start, c.trans, c.emit, c.obs);
    const double ll = LogLikelihood(hmm, c.obs);
    if (truth.total == 0.0) {
      ++impossible;
      EXPECT_EQ(ll, kLogZero) << "case " << k;
      continue;
    }
    const double expected = std::log(truth.total);
    EXPECT_NEAR(ll, expected, LogTolerance(expected)) << "case " << k;
  }
  // The zeros must actually exercise the impossible branch, and not always.
  EXPECT_GT(impossible, 0);
  EXPECT_LT(impossible, kNumRandomModels / 2);
}

TEST(HmmBruteForce, ViterbiLogProbabilityIsMaxOverAllPaths) {
  std::mt19937_64 rng(1002);
  for (int k = 0; k < kNumRandomModels; ++k) {
    const RandomCase c = MakeRandomCase(rng, 0.25);
    const DiscreteHmm hmm(c.start, c.trans, c.emit);
    const auto truth = EnumerateHmm(c.start, c.trans, c.emit, c.obs);
    const ViterbiResult v = Viterbi(hmm, c.obs);
    ASSERT_EQ(v.path.size(), c.obs.size()) << "case " << k;
    if (truth.max_joint == 0.0) {
      EXPECT_EQ(v.log_probability, kLogZero) << "case " << k;
      continue;
    }
    const double expected = std::log(truth.max_joint);
    EXPECT_NEAR(v.log_probability, expected, LogTolerance(expected)) << "case " << k;
    // The path: with exact zeros ties are possible, so accept any path whose
    // brute-force joint equals the maximum (14-factor products: relative error
    // <= 14 eps, far inside 1e-12).
    const double joint = testing::PathJoint(c.start, c.trans, c.emit, v.path, c.obs);
    EXPECT_NEAR(joint, truth.max_joint, 1e-12 * truth.max_joint) << "case " << k;
  }
}

TEST(HmmBruteForce, ViterbiPathIsTheUniqueArgmaxWithoutZeros) {
  // No zeros: entries in [0.05, 1) before normalising, so exact ties have
  // probability 0; the path must then equal the enumerated argmax exactly
  // (unless two joints are within 1e-9 relative, which would be a near-tie).
  std::mt19937_64 rng(1003);
  for (int k = 0; k < kNumRandomModels; ++k) {
    const RandomCase c = MakeRandomCase(rng, 0.0);
    const DiscreteHmm hmm(c.start, c.trans, c.emit);
    double best = -1.0, second = -1.0;
    std::vector<int> argmax;
    testing::ForEachPath(static_cast<int>(c.start.size()), static_cast<int>(c.obs.size()),
                         [&](const std::vector<int>& path) {
                           const double p = testing::PathJoint(c.start, c.trans, c.emit, path, c.obs);
                           if (p > best) {
                             second = best;
                             best = p;
                             argmax = path;
                           } else if (p > second) {
                             second = p;
                           }
                         });
    if (second > best * (1.0 - 1e-9)) continue;  // near-tie: covered by the test above
    EXPECT_EQ(Viterbi(hmm, c.obs).path, argmax) << "case " << k;
  }
}

TEST(HmmBruteForce, ViterbiTiesGoToTheLowerStateIndex) {
  // Every path has the same joint probability (identical rows everywhere): the
  // documented tie-break must return the all-zero path.
  const DiscreteHmm hmm(Eigen::Vector3d::Constant(1.0 / 3), Eigen::Matrix3d::Constant(1.0 / 3),
                        Eigen::MatrixXd::Constant(3, 2, 0.5));
  const std::vector<int> obs{0, 1, 1, 0, 1};
  const ViterbiResult v = Viterbi(hmm, obs);
  EXPECT_EQ(v.path, std::vector<int>(obs.size(), 0));
  EXPECT_NEAR(v.log_probability, 5 * std::log(1.0 / 3) + 5 * std::log(0.5), 1e-12);
}

TEST(HmmBruteForce, ForwardBackwardPosteriorsAreEnumeratedMarginals) {
  std::mt19937_64 rng(1004);
  for (int k = 0; k < kNumRandomModels; ++k) {
    const RandomCase c = MakeRandomCase(rng, 0.25);
    const DiscreteHmm hmm(c.start, c.trans, c.emit);
    const auto truth = EnumerateHmm(c.start, c.trans, c.emit, c.obs);
    if (truth.total == 0.0) {
      EXPECT_THROW(ForwardBackward(hmm, c.obs), std::invalid_argument) << "case " << k;
      continue;
    }
    const PosteriorResult fb = ForwardBackward(hmm, c.obs);
    const double expected_ll = std::log(truth.total);
    EXPECT_NEAR(fb.log_likelihood, expected_ll, LogTolerance(expected_ll)) << "case " << k;
    ASSERT_EQ(fb.posteriors.rows(), truth.marginals.rows());
    ASSERT_EQ(fb.posteriors.cols(), truth.marginals.cols());
    // Marginals are ratios of brute-force sums (relative error ~5e-13) and, in the
    // library, exp of log differences (absolute error ~ eps * |log P(y)|): 1e-9.
    for (Eigen::Index t = 0; t < fb.posteriors.rows(); ++t) {
      for (Eigen::Index i = 0; i < fb.posteriors.cols(); ++i) {
        EXPECT_NEAR(fb.posteriors(t, i), truth.marginals(t, i), 1e-9)
            << "case " << k << " t=" << t << " i=" << i;
      }
    }
  }
}

TEST(HmmBruteForce, EmptySequence) {
  const DiscreteHmm hmm(Eigen::Vector2d(0.5, 0.5), Eigen::Matrix2d::Identity(),
                        Eigen::Matrix2d::Identity());
  const std::vector<int> none;
  EXPECT_EQ(LogLikelihood(hmm, none), 0.0);
  EXPECT_TRUE(Viterbi(hmm, none).path.empty());
  EXPECT_EQ(ForwardBackward(hmm, none).posteriors.rows(), 0);
}

TEST(HmmBruteForce, SymbolOutsideAlphabetIsRejected) {
  const DiscreteHmm hmm(Eigen::Vector2d(0.5, 0.5), Eigen::Matrix2d::Identity(),
                        Eigen::Matrix2d::Identity());
  const std::vector<int> bad{0, 2};
  EXPECT_THROW(LogLikelihood(hmm, bad), std::invalid_argument);
  EXPECT_THROW(Viterbi(hmm, bad), std::invalid_argument);
  EXPECT_THROW(ForwardBackward(hmm, bad), std::invalid_argument);
  const std::vector<int> negative{-1};
  EXPECT_THROW(LogLikelihood(hmm, negative), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Long sequences: linear-space P(y) underflows, log space must not.

// Independent scaled forward-backward (Rabiner's scaling): alpha normalised at
// every step, log P(y) = sum_t log c_t; beta scaled by the same c_t.
struct ScaledResult {
  double log_likelihood = 0.0;
  Eigen::MatrixXd posteriors;
};
ScaledResult ScaledForwardBackward(const Eigen::VectorXd& start, const Eigen::MatrixXd& trans,
                                   const Eigen::MatrixXd& emit, const std::vector<int>& obs) {
  const auto T = static_cast<Eigen::Index>(obs.size());
  const Eigen::Index n = start.size();
  Eigen::MatrixXd alpha(T, n), beta(T, n);
  Eigen::VectorXd c(T);
  for (Eigen::Index t = 0; t < T; ++t) {
    const int y = obs[static_cast<std::size_t>(t)];
    Eigen::RowVectorXd a = t == 0 ? start.transpose() : Eigen::RowVectorXd(alpha.row(t - 1) * trans);
    a = a.cwiseProduct(emit.col(y).transpose());
    c(t) = a.sum();
    alpha.row(t) = a / c(t);
  }
  beta.row(T - 1).setOnes();
  for (Eigen::Index t = T - 2; t >= 0; --t) {
    const int y = obs[static_cast<std::size_t>(t + 1)];
    beta.row(t) = (trans * emit.col(y).cwiseProduct(beta.row(t + 1).transpose())).transpose() / c(t + 1);
  }
  ScaledResult r;
  r.log_likelihood = c.array().log().sum();
  r.posteriors = alpha.cwiseProduct(beta);
  return r;
}

TEST(HmmLongSequence, LogLikelihoodMatchesScaledForwardWithoutUnderflow) {
  // N = 3 states, M = 1000 symbols with near-uniform emissions: every step has
  // probability ~1e-3, so P(y) ~ 1e-15000, far below the smallest double.
  std::mt19937_64 rng(2001);
  const int n = 3, m = 1000, T = 5000;
  const Eigen::MatrixXd trans = RandomStochastic(rng, n, n, 0.0);
  const Eigen::MatrixXd emit = RandomStochastic(rng, n, m, 0.0);
  const Eigen::VectorXd start = RandomStochastic(rng, 1, n, 0.0).row(0).transpose();
  std::vector<int> obs;
  for (int t = 0; t < T; ++t) obs.push_back(UniformInt(rng, m));
  const DiscreteHmm hmm(start, trans, emit);

  const ScaledResult truth = ScaledForwardBackward(start, trans, emit, obs);
  const double ll = LogLikelihood(hmm, obs);
  ASSERT_TRUE(std::isfinite(ll));
  EXPECT_LT(ll, std::log(std::numeric_limits<double>::denorm_min()));  // truly underflows
  // Error budget: the library carries log alpha_t ~ t * log(1e-3); each of its T
  // steps rounds a number of magnitude <= |ll| (eps * |ll|) in a few operations,
  // so its worst-case accumulated error is ~4 T eps |ll|; the scaled recursion's
  // error is a few eps per step on log c_t (~4 T eps absolute, much smaller).
  const double tol = 4.0 * T * kEps * std::abs(truth.log_likelihood);
  EXPECT_NEAR(ll, truth.log_likelihood, tol);

  const PosteriorResult fb = ForwardBackward(hmm, obs);
  EXPECT_NEAR(fb.log_likelihood, truth.log_likelihood, tol);
  // Posteriors are exp(log alpha + log beta - ll): an absolute error delta in the
  // exponent (delta <= tol as above) is a relative error delta in the posterior.
  for (Eigen::Index t = 0; t < T; ++t) {
    ASSERT_NEAR(fb.posteriors.row(t).sum(), 1.0, tol) << "t=" << t;
    for (Eigen::Index i = 0; i < n; ++i) {
      ASSERT_NEAR(fb.posteriors(t, i), truth.posteriors(t, i), tol) << "t=" << t << " i=" << i;
    }
  }
  // Viterbi is finite as well (no -inf from underflow).
  EXPECT_TRUE(std::isfinite(Viterbi(hmm, obs).log_probability));
}

// ---------------------------------------------------------------------------
// Baum-Welch.

std::vector<int> SampleSequence(const Eigen::VectorXd& start, const Eigen::MatrixXd& trans,
                                const Eigen::MatrixXd& emit, int T, std::mt19937_64& rng) {
  std::vector<int> y;
  int x = testing::SampleIndex(start, rng);
  for (int t = 0; t < T; ++t) {
    if (t > 0) x = testing::SampleIndex(trans.row(x), rng);
    y.push_back(testing::SampleIndex(emit.row(x), rng));
  }
  return y;
}

TEST(HmmBaumWelch, LogLikelihoodNeverDecreases) {
  std::mt19937_64 rng(3001);
  for (int k = 0; k < 20; ++k) {
    const int n = 2 + UniformInt(rng, 2);
    const int m = 2 + UniformInt(rng, 3);
    // Data from one random model (with zeros), initial guess from another without
    // zeros so no sequence is impossible under it.
    const Eigen::VectorXd s0 = RandomStochastic(rng, 1, n, 0.2).row(0).transpose();
    const Eigen::MatrixXd a0 = RandomStochastic(rng, n, n, 0.2);
    const Eigen::MatrixXd b0 = RandomStochastic(rng, n, m, 0.2);
    std::vector<std::vector<int>> data;
    int total_symbols = 0;
    for (int s = 0; s < 5; ++s) {
      data.push_back(SampleSequence(s0, a0, b0, 10 + UniformInt(rng, 40), rng));
      total_symbols += static_cast<int>(data.back().size());
    }
    const DiscreteHmm initial(RandomStochastic(rng, 1, n, 0.0).row(0).transpose(),
                              RandomStochastic(rng, n, n, 0.0), RandomStochastic(rng, n, m, 0.0));
    BaumWelchParams params;
    params.max_iterations = 60;
    params.tolerance = 0.0;  // run every iteration: the flat tail is where rounding shows
    const BaumWelchResult r = BaumWelch(initial, data, params);
    ASSERT_GE(r.log_likelihoods.size(), 2u);
    // EM never decreases the likelihood in exact arithmetic. The computed total
    // log-likelihood has rounding error ~ (#LogAdds ~ N * T_total) * eps * |ll|;
    // near convergence the true gains are ~0 and only that noise is left, so a
    // step may "decrease" by at most twice that.
    const double ll_scale = std::abs(r.log_likelihoods.front());
    const double tol = 2.0 * n * total_symbols * kEps * ll_scale;
    ASSERT_LT(tol, 1e-9);  // the budget is that small: a real decrease cannot hide
    for (std::size_t i = 1; i < r.log_likelihoods.size(); ++i) {
      EXPECT_GE(r.log_likelihoods[i], r.log_likelihoods[i - 1] - tol)
          << "model " << k << " iteration " << i;
    }
    // The final model is valid (constructed) and at least as good as the start.
    EXPECT_GE(LogLikelihood(r.model, data[0]) + LogLikelihood(r.model, data[1]) +
                  LogLikelihood(r.model, data[2]) + LogLikelihood(r.model, data[3]) +
                  LogLikelihood(r.model, data[4]),
              r.log_likelihoods.front() - tol);
  }
}

TEST(HmmBaumWelch, RecoversWellSeparatedTwoStateModel) {
  Eigen::Vector2d start(0.9, 0.1);
  Eigen::Matrix2d trans;
  trans << 0.95, 0.05,
           0.10, 0.90;
  Eigen::MatrixXd emit(2, 3);
  emit << 0.80, 0.15, 0.05,
          0.05, 0.15, 0.80;
  std::mt19937_64 rng(3002);
  const int num_seq = 400, length = 100;
  std::vector<std::vector<int>> data;
  for (int s = 0; s < num_seq; ++s) data.push_back(SampleSequence(start, trans, emit, length, rng));

  Eigen::MatrixXd emit0(2, 3);
  emit0 << 0.5, 0.3, 0.2,
           0.2, 0.3, 0.5;
  Eigen::Matrix2d trans0;
  trans0 << 0.7, 0.3,
            0.3, 0.7;
  const DiscreteHmm initial(Eigen::Vector2d(0.6, 0.4), trans0, emit0);
  BaumWelchParams params;
  params.tolerance = 1e-8;
  params.max_iterations = 500;
  const BaumWelchResult r = BaumWelch(initial, data, params);
  EXPECT_TRUE(r.converged);

  // Tolerance: an estimated probability p from n_eff (expected) observations has
  // standard error sqrt(p (1-p) / n_eff). The states are latent, which inflates the
  // variance; with emissions this well separated a factor 2 on the standard error
  // is generous. Accept 4 such inflated standard errors (fixed seed: not flaky).
  // Stationary occupancy: pi = (2/3, 1/3); n_eff(state) = pi * num_seq * length.
  const double total = num_seq * length;
  const Eigen::Vector2d occupancy(total * 2.0 / 3.0, total / 3.0);
  const auto tol = [](double p, double n_eff) { return 4.0 * 2.0 * std::sqrt(p * (1.0 - p) / n_eff); };
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(r.model.start()(i), start(i), tol(start(i), num_seq)) << "start " << i;
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(r.model.transition()(i, j), trans(i, j), tol(trans(i, j), occupancy(i)))
          << "transition " << i << "," << j;
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(r.model.emission()(i, k), emit(i, k), tol(emit(i, k), occupancy(i)))
          << "emission " << i << "," << k;
    }
  }
}

TEST(HmmBaumWelch, RejectsEmptyTrainingSet) {
  const DiscreteHmm hmm(Eigen::Vector2d(0.5, 0.5), Eigen::Matrix2d::Constant(0.5),
                        Eigen::Matrix2d::Constant(0.5));
  EXPECT_THROW(BaumWelch(hmm, {}), std::invalid_argument);
}

TEST(HmmBaumWelch, RejectsSequenceImpossibleUnderInitialModel) {
  // State 0 only emits symbol 0, state 1 only symbol 1, and 0 -> 1 is impossible
  // from a start in 0: the sequence 0, 1 has probability 0.
  Eigen::Matrix2d trans;
  trans << 1.0, 0.0,
           0.0, 1.0;
  const DiscreteHmm hmm(Eigen::Vector2d(1.0, 0.0), trans, Eigen::Matrix2d::Identity());
  EXPECT_THROW(BaumWelch(hmm, {{0, 0}, {0, 1}}), std::invalid_argument);
  try {
    BaumWelch(hmm, {{0, 0}, {0, 1}});
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("sequence 1"));
  }
}

// ---------------------------------------------------------------------------
// Constructor validation: the message names the offending row or entry.

std::string ConstructionError(const Eigen::VectorXd& s, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  try {
    DiscreteHmm hmm(s, a, b);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

class HmmConstructor : public ::testing::Test {
 protected:
  Eigen::VectorXd start_ = Eigen::Vector2d(0.25, 0.75);
  Eigen::MatrixXd trans_ = (Eigen::Matrix2d() << 0.9, 0.1, 0.2, 0.8).finished();
  Eigen::MatrixXd emit_ = (Eigen::MatrixXd(2, 3) << 0.5, 0.25, 0.25, 0.1, 0.1, 0.8).finished();
};

TEST_F(HmmConstructor, AcceptsValidModel) {
  EXPECT_NO_THROW(DiscreteHmm(start_, trans_, emit_));
  const DiscreteHmm hmm(start_, trans_, emit_);
  EXPECT_EQ(hmm.num_states(), 2);
  EXPECT_EQ(hmm.num_symbols(), 3);
}

TEST_F(HmmConstructor, RowNotSummingToOneNamesTheRow) {
  trans_(1, 1) = 0.7;
  EXPECT_THAT(ConstructionError(start_, trans_, emit_), HasSubstr("transition[1]"));
  trans_(1, 1) = 0.8;
  emit_(0, 2) = 0.35;
  EXPECT_THAT(ConstructionError(start_, trans_, emit_), HasSubstr("emission[0]"));
  emit_(0, 2) = 0.25;
  start_(0) = 0.3;
  EXPECT_THAT(ConstructionError(start_, trans_, emit_), HasSubstr("start"));
}

TEST_F(HmmConstructor, NegativeEntryNamesTheEntry) {
  trans_(0, 0) = 1.1;
  trans_(0, 1) = -0.1;  // sums to 1, but is not a distribution
  const std::string msg = ConstructionError(start_, trans_, emit_);
  EXPECT_THAT(msg, HasSubstr("transition[0]"));
  EXPECT_THAT(msg, HasSubstr("[0]"));
}

TEST_F(HmmConstructor, NanEntryNamesTheEntry) {
  emit_(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(ConstructionError(start_, trans_, emit_), HasSubstr("emission[1][2]"));
  emit_(1, 2) = 0.8;
  start_(1) = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ConstructionError(start_, trans_, emit_), HasSubstr("start[1]"));
}

TEST_F(HmmConstructor, WrongShapesAreRejected) {
  EXPECT_THAT(ConstructionError(start_, Eigen::Matrix3d::Identity(), emit_), HasSubstr("transition"));
  EXPECT_THAT(ConstructionError(start_, trans_, Eigen::MatrixXd::Constant(3, 3, 1.0 / 3)),
              HasSubstr("emission"));
  EXPECT_THAT(ConstructionError(start_, trans_, Eigen::MatrixXd(2, 0)), HasSubstr("emission"));
  EXPECT_THAT(ConstructionError(Eigen::VectorXd(0), Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1)),
              HasSubstr("start"));
}

TEST_F(HmmConstructor, SumToleranceIsHonoured) {
  // Within kSumTolerance (1e-9): accepted; 10x beyond it: rejected.
  trans_(0, 0) = 0.9 + 0.5e-9;
  EXPECT_NO_THROW(DiscreteHmm(start_, trans_, emit_));
  trans_(0, 0) = 0.9 + 1e-8;
  EXPECT_THAT(ConstructionError(start_, trans_, emit_), HasSubstr("transition[0]"));
}

}  // namespace
}  // namespace faultline::isolation
