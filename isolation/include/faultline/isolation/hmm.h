#pragma once
/// @file
/// A plain discrete hidden Markov model and its standard algorithms, all in log
/// space: Viterbi, forward-backward, log-likelihood and Baum-Welch. This is the
/// building block of the hierarchical failure models and is usable on its own
/// (and from `faultline hmm`) to cross-check against other HMM libraries.

#include <span>
#include <vector>

#include <Eigen/Core>

namespace faultline::isolation {

/// A validated discrete HMM with N states and M symbols (model object: immutable).
///   start(i)         = P(x_1 = i)
///   transition(i, j) = P(x_{t+1} = j | x_t = i)
///   emission(i, k)   = P(y_t = k | x_t = i)
class DiscreteHmm {
 public:
  /// Throws std::invalid_argument naming the entry when a shape disagrees, an entry
  /// is negative, above 1 or not finite, or a distribution does not sum to 1
  /// within kSumTolerance.
  DiscreteHmm(Eigen::VectorXd start, Eigen::MatrixXd transition, Eigen::MatrixXd emission);

  /// Rows are accepted when |sum - 1| <= kSumTolerance: loose enough for values
  /// written with 12 significant digits, tight enough to catch a typo.
  static constexpr double kSumTolerance = 1e-9;

  int num_states() const { return static_cast<int>(start_.size()); }
  int num_symbols() const { return static_cast<int>(emission_.cols()); }
  const Eigen::VectorXd& start() const { return start_; }
  const Eigen::MatrixXd& transition() const { return transition_; }
  const Eigen::MatrixXd& emission() const { return emission_; }
  const Eigen::VectorXd& log_start() const { return log_start_; }
  const Eigen::MatrixXd& log_transition() const { return log_transition_; }
  const Eigen::MatrixXd& log_emission() const { return log_emission_; }

 private:
  Eigen::VectorXd start_;
  Eigen::MatrixXd transition_;
  Eigen::MatrixXd emission_;
  Eigen::VectorXd log_start_;
  Eigen::MatrixXd log_transition_;
  Eigen::MatrixXd log_emission_;
};

/// The most probable latent path and its joint log-probability log P(x*, y).
/// Ties are broken toward the lower state index, so the result is deterministic.
struct ViterbiResult {
  std::vector<int> path;
  double log_probability = 0.0;  ///< kLogZero when the observations are impossible
};

/// Smoothed marginals P(x_t = i | y_1..T) and log P(y_1..T).
struct PosteriorResult {
  double log_likelihood = 0.0;
  Eigen::MatrixXd posteriors;  ///< T x N; rows sum to 1 (NaN rows never: see below)
};

/// Throws std::invalid_argument when a symbol is outside [0, M).
ViterbiResult Viterbi(const DiscreteHmm& model, std::span<const int> observations);

/// log P(y_1..T) by the forward algorithm; 0 for an empty sequence, kLogZero when
/// the sequence is impossible under the model.
double LogLikelihood(const DiscreteHmm& model, std::span<const int> observations);

/// Forward-backward. Throws std::invalid_argument when the sequence is impossible
/// under the model (posteriors are undefined then) or a symbol is out of range.
PosteriorResult ForwardBackward(const DiscreteHmm& model, std::span<const int> observations);

struct BaumWelchParams {
  int max_iterations = 200;
  /// Stop when the total log-likelihood improves by less than this (nats).
  double tolerance = 1e-9;
  /// Added to every expected count before normalising (Laplace smoothing); 0 is
  /// plain maximum likelihood, which may drive entries to exactly 0.
  double pseudocount = 0.0;
};

struct BaumWelchResult {
  DiscreteHmm model;
  /// Total log-likelihood of the sequences before each update; non-decreasing when
  /// pseudocount is 0 (EM's guarantee, checked in the tests).
  std::vector<double> log_likelihoods;
  int iterations = 0;
  bool converged = false;
};

/// Baum-Welch (EM) re-estimation of all three distributions from several
/// independent sequences. Throws std::invalid_argument for an empty training set
/// or a sequence impossible under the initial model.
BaumWelchResult BaumWelch(const DiscreteHmm& initial,
                          const std::vector<std::vector<int>>& sequences,
                          const BaumWelchParams& params = {});

}  // namespace faultline::isolation
