#include "faultline/isolation/hmm.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "faultline/isolation/log_math.h"

namespace faultline::isolation {
namespace {

void CheckDistribution(const Eigen::Ref<const Eigen::RowVectorXd>& row, const std::string& what) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < row.size(); ++k) {
    const double p = row(k);
    if (!std::isfinite(p) || p < 0.0 || p > 1.0) {
      std::ostringstream msg;
      msg << what << "[" << k << "] = " << p << " is not a probability in [0, 1]";
      throw std::invalid_argument(msg.str());
    }
    sum += p;
  }
  if (std::abs(sum - 1.0) > DiscreteHmm::kSumTolerance) {
    std::ostringstream msg;
    msg.precision(12);
    msg << what << " sums to " << sum << ", not 1";
    throw std::invalid_argument(msg.str());
  }
}

Eigen::MatrixXd ElementwiseLog(const Eigen::MatrixXd& m) {
  return m.unaryExpr([](double p) { return SafeLog(p); });
}

void CheckSymbols(const DiscreteHmm& model, std::span<const int> obs) {
  for (std::size_t t = 0; t < obs.size(); ++t) {
    if (obs[t] < 0 || obs[t] >= model.num_symbols()) {
      throw std::invalid_argument("observations[" + std::to_string(t) + "] = " +
                                  std::to_string(obs[t]) + " is outside the alphabet [0, " +
                                  std::to_string(model.num_symbols()) + ")");
    }
  }
}

// log alpha_t(i) = log P(y_1..t, x_t = i), T x N.
Eigen::MatrixXd ForwardLog(const DiscreteHmm& m, std::span<const int> obs) {
  const int n = m.num_states();
  const auto T = static_cast<Eigen::Index>(obs.size());
  Eigen::MatrixXd alpha(T, n);
  for (int i = 0; i < n; ++i) alpha(0, i) = m.log_start()(i) + m.log_emission()(i, obs[0]);
  for (Eigen::Index t = 1; t < T; ++t) {
    for (int j = 0; j < n; ++j) {
      double acc = kLogZero;
      for (int i = 0; i < n; ++i) acc = LogAdd(acc, alpha(t - 1, i) + m.log_transition()(i, j));
      alpha(t, j) = acc + m.log_emission()(j, obs[static_cast<std::size_t>(t)]);
    }
  }
  return alpha;
}

// log beta_t(i) = log P(y_t+1..T | x_t = i), T x N.
Eigen::MatrixXd BackwardLog(const DiscreteHmm& m, std::span<const int> obs) {
  const int n = m.num_states();
  const auto T = static_cast<Eigen::Index>(obs.size());
  Eigen::MatrixXd beta(T, n);
  beta.row(T - 1).setZero();
  for (Eigen::Index t = T - 2; t >= 0; --t) {
    const int y = obs[static_cast<std::size_t>(t + 1)];
    for (int i = 0; i < n; ++i) {
      double acc = kLogZero;
      for (int j = 0; j < n; ++j) {
        acc = LogAdd(acc, m.log_transition()(i, j) + m.log_emission()(j, y) + beta(t + 1, j));
      }
      beta(t, i) = acc;
    }
  }
  return beta;
}

double LogSumRow(const Eigen::Ref<const Eigen::RowVectorXd>& row) {
  double acc = kLogZero;
  for (Eigen::Index i = 0; i < row.size(); ++i) acc = LogAdd(acc, row(i));
  return acc;
}

}  // namespace

DiscreteHmm::DiscreteHmm(Eigen::VectorXd start, Eigen::MatrixXd transition,
                         Eigen::MatrixXd emission)
    : start_(std::move(start)), transition_(std::move(transition)), emission_(std::move(emission)) {
  const auto n = start_.size();
  if (n == 0) throw std::invalid_argument("start: an HMM needs at least one state");
  if (transition_.rows() != n || transition_.cols() != n) {
    throw std::invalid_argument("transition is " + std::to_string(transition_.rows()) + " x " +
                                std::to_string(transition_.cols()) + ", expected " +
                                std::to_string(n) + " x " + std::to_string(n));
  }
  if (emission_.rows() != n || emission_.cols() == 0) {
    throw std::invalid_argument("emission is " + std::to_string(emission_.rows()) + " x " +
                                std::to_string(emission_.cols()) + ", expected " +
                                std::to_string(n) + " x M with M >= 1");
  }
  CheckDistribution(start_.transpose(), "start");
  for (Eigen::Index i = 0; i < n; ++i) {
    CheckDistribution(transition_.row(i), "transition[" + std::to_string(i) + "]");
    CheckDistribution(emission_.row(i), "emission[" + std::to_string(i) + "]");
  }
  log_start_ = ElementwiseLog(start_);
  log_transition_ = ElementwiseLog(transition_);
  log_emission_ = ElementwiseLog(emission_);
}

ViterbiResult Viterbi(const DiscreteHmm& m, std::span<const int> obs) {
  CheckSymbols(m, obs);
  ViterbiResult result;
  if (obs.empty()) return result;
  const int n = m.num_states();
  const auto T = static_cast<Eigen::Index>(obs.size());
  Eigen::MatrixXd v(T, n);
  Eigen::MatrixXi back(T, n);
  for (int i = 0; i < n; ++i) v(0, i) = m.log_start()(i) + m.log_emission()(i, obs[0]);
  for (Eigen::Index t = 1; t < T; ++t) {
    for (int j = 0; j < n; ++j) {
      int best = 0;
      double best_score = v(t - 1, 0) + m.log_transition()(0, j);
      for (int i = 1; i < n; ++i) {
        const double score = v(t - 1, i) + m.log_transition()(i, j);
        if (score > best_score) {  // strict: ties keep the lower index
          best_score = score;
          best = i;
        }
      }
      v(t, j) = best_score + m.log_emission()(j, obs[static_cast<std::size_t>(t)]);
      back(t, j) = best;
    }
  }
  int state = 0;
  for (int i = 1; i < n; ++i) {
    if (v(T - 1, i) > v(T - 1, state)) state = i;
  }
  result.log_probability = v(T - 1, state);
  result.path.assign(obs.size(), 0);
  for (Eigen::Index t = T - 1; t >= 0; --t) {
    result.path[static_cast<std::size_t>(t)] = state;
    if (t > 0) state = back(t, state);
  }
  return result;
}

double LogLikelihood(const DiscreteHmm& m, std::span<const int> obs) {
  CheckSymbols(m, obs);
  if (obs.empty()) return 0.0;
  const Eigen::MatrixXd alpha = ForwardLog(m, obs);
  return LogSumRow(alpha.row(alpha.rows() - 1));
}

PosteriorResult ForwardBackward(const DiscreteHmm& m, std::span<const int> obs) {
  CheckSymbols(m, obs);
  PosteriorResult result;
  if (obs.empty()) {
    result.posteriors.resize(0, m.num_states());
    return result;
  }
  const Eigen::MatrixXd alpha = ForwardLog(m, obs);
  const Eigen::MatrixXd beta = BackwardLog(m, obs);
  result.log_likelihood = LogSumRow(alpha.row(alpha.rows() - 1));
  if (result.log_likelihood == kLogZero) {
    throw std::invalid_argument("the observation sequence has probability 0 under the model");
  }
  result.posteriors = ((alpha + beta).array() - result.log_likelihood).exp().matrix();
  return result;
}

BaumWelchResult BaumWelch(const DiscreteHmm& initial,
                          const std::vector<std::vector<int>>& sequences,
                          const BaumWelchParams& params) {
  if (sequences.empty()) throw std::invalid_argument("Baum-Welch needs at least one sequence");
  if (params.pseudocount < 0.0 || !std::isfinite(params.pseudocount)) {
    throw std::invalid_argument("pseudocount must be finite and >= 0");
  }
  const int n = initial.num_states();
  const int m_sym = initial.num_symbols();
  BaumWelchResult result{initial, {}, 0, false};
  for (int iter = 0; iter < params.max_iterations; ++iter) {
    const DiscreteHmm& model = result.model;
    Eigen::VectorXd start_count = Eigen::VectorXd::Constant(n, params.pseudocount);
    Eigen::MatrixXd trans_count = Eigen::MatrixXd::Constant(n, n, params.pseudocount);
    Eigen::MatrixXd emit_count = Eigen::MatrixXd::Constant(n, m_sym, params.pseudocount);
    double total = 0.0;
    for (std::size_t s = 0; s < sequences.size(); ++s) {
      const std::vector<int>& obs = sequences[s];
      if (obs.empty()) continue;
      CheckSymbols(model, obs);
      const Eigen::MatrixXd alpha = ForwardLog(model, obs);
      const Eigen::MatrixXd beta = BackwardLog(model, obs);
      const double ll = LogSumRow(alpha.row(alpha.rows() - 1));
      if (ll == kLogZero) {
        throw std::invalid_argument("sequence " + std::to_string(s) +
                                    " has probability 0 under the current model");
      }
      total += ll;
      const auto T = static_cast<Eigen::Index>(obs.size());
      for (Eigen::Index t = 0; t < T; ++t) {
        for (int i = 0; i < n; ++i) {
          const double gamma = std::exp(alpha(t, i) + beta(t, i) - ll);
          if (t == 0) start_count(i) += gamma;
          emit_count(i, obs[static_cast<std::size_t>(t)]) += gamma;
          if (t + 1 < T) {
            const int y = obs[static_cast<std::size_t>(t + 1)];
            for (int j = 0; j < n; ++j) {
              trans_count(i, j) += std::exp(alpha(t, i) + model.log_transition()(i, j) +
                                            model.log_emission()(j, y) + beta(t + 1, j) - ll);
            }
          }
        }
      }
    }
    result.log_likelihoods.push_back(total);
    result.iterations = iter + 1;
    if (iter > 0) {
      const double gain = total - result.log_likelihoods[result.log_likelihoods.size() - 2];
      if (std::abs(gain) < params.tolerance) {
        result.converged = true;
        break;
      }
    }
    // Normalise; a row with no expected counts (state never visited) keeps its old
    // distribution rather than becoming 0/0.
    auto normalise = [](Eigen::MatrixXd counts, const Eigen::MatrixXd& old) {
      for (Eigen::Index i = 0; i < counts.rows(); ++i) {
        const double sum = counts.row(i).sum();
        if (sum > 0.0) {
          counts.row(i) /= sum;
        } else {
          counts.row(i) = old.row(i);
        }
      }
      return counts;
    };
    Eigen::MatrixXd start_row = normalise(start_count.transpose(), model.start().transpose());
    Eigen::MatrixXd trans = normalise(trans_count, model.transition());
    Eigen::MatrixXd emit = normalise(emit_count, model.emission());
    result.model = DiscreteHmm(start_row.transpose(), trans, emit);
  }
  return result;
}

}  // namespace faultline::isolation
