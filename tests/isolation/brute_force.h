#pragma once
/// @file
/// Independent truth for the isolation tests: random small models and brute-force
/// enumeration of every latent assignment, in plain linear-space arithmetic. Nothing
/// here reuses the library's recursions; the only shared code is the public API
/// used to build models and drive them.

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "faultline/isolation/features.h"
#include "faultline/isolation/isolator.h"
#include "faultline/isolation/observation.h"

namespace faultline::isolation::testing {

inline constexpr double kEps = 2.220446049250313e-16;  // DBL_EPSILON

/// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform
/// (std::uniform_real_distribution is implementation-defined).
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in [lo, hi).
inline double UniformIn(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

/// Uniform integer in [0, n).
inline int UniformInt(std::mt19937_64& rng, int n) {
  return static_cast<int>(rng() % static_cast<std::uint64_t>(n));
}

/// A random distribution over n outcomes. Each entry is exactly 0 with probability
/// zero_prob (at least one entry stays positive); positive entries are drawn from
/// [0.05, 1) before normalising, so none is tiny.
inline std::vector<double> RandomDistribution(std::mt19937_64& rng, int n, double zero_prob) {
  std::vector<double> p(static_cast<std::size_t>(n));
  bool any = false;
  for (double& v : p) {
    v = Uniform01(rng) < zero_prob ? 0.0 : UniformIn(rng, 0.05, 1.0);
    any = any || v > 0.0;
  }
  if (!any) p[static_cast<std::size_t>(UniformInt(rng, n))] = UniformIn(rng, 0.05, 1.0);
  double sum = 0.0;
  for (double v : p) sum += v;
  for (double& v : p) v /= sum;
  return p;
}

inline Eigen::VectorXd ToVector(const std::vector<double>& p) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) v(static_cast<Eigen::Index>(i)) = p[i];
  return v;
}

/// A random rows x cols row-stochastic matrix.
inline Eigen::MatrixXd RandomStochastic(std::mt19937_64& rng, int rows, int cols, double zero_prob) {
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) m.row(i) = ToVector(RandomDistribution(rng, cols, zero_prob)).transpose();
  return m;
}

/// Draws an index from a distribution given as a row of probabilities.
template <class Row>
int SampleIndex(const Row& p, std::mt19937_64& rng) {
  const double u = Uniform01(rng);
  double acc = 0.0;
  const auto n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    acc += p(i);
    if (u < acc) return i;
  }
  return n - 1;
}

// ---------------------------------------------------------------------------
// Plain HMM: every latent path.

/// Calls f(path) for each of the n^T paths (odometer order).
template <class F>
void ForEachPath(int n_states, int length, F&& f) {
  std::vector<int> path(static_cast<std::size_t>(length), 0);
  while (true) {
    f(static_cast<const std::vector<int>&>(path));
    int t = length - 1;
    while (t >= 0 && ++path[static_cast<std::size_t>(t)] == n_states) {
      path[static_cast<std::size_t>(t)] = 0;
      --t;
    }
    if (t < 0) return;
  }
}

/// P(x, y) in linear space: a product of 2T factors.
inline double PathJoint(const Eigen::VectorXd& start, const Eigen::MatrixXd& trans,
                        const Eigen::MatrixXd& emit, const std::vector<int>& path,
                        const std::vector<int>& obs) {
  double p = start(path[0]) * emit(path[0], obs[0]);
  for (std::size_t t = 1; t < path.size(); ++t) {
    p *= trans(path[t - 1], path[t]) * emit(path[t], obs[t]);
  }
  return p;
}

struct HmmEnumeration {
  double total = 0.0;      ///< P(y) = sum over paths
  double max_joint = 0.0;  ///< max over paths of P(x, y)
  Eigen::MatrixXd marginals;  ///< T x N: sum over paths with x_t = i, divided by total
};

inline HmmEnumeration EnumerateHmm(const Eigen::VectorXd& start, const Eigen::MatrixXd& trans,
                                   const Eigen::MatrixXd& emit, const std::vector<int>& obs) {
  const int n = static_cast<int>(start.size());
  const int T = static_cast<int>(obs.size());
  HmmEnumeration out;
  out.marginals = Eigen::MatrixXd::Zero(T, n);
  ForEachPath(n, T, [&](const std::vector<int>& path) {
    const double p = PathJoint(start, trans, emit, path, obs);
    out.total += p;
    out.max_joint = std::max(out.max_joint, p);
    for (int t = 0; t < T; ++t) out.marginals(t, path[static_cast<std::size_t>(t)]) += p;
  });
  if (out.total > 0.0) out.marginals /= out.total;
  return out;
}

// ---------------------------------------------------------------------------
// HHMM of one isolator instance (isolator.h's file comment), every joint
// assignment of upper latents z_0..z_K and lower latents x of every node.

struct ChainParams {
  double prior = 0.0;
  double onset = 0.0;
  double recovery = 0.0;
  double tick_onset = 0.0;  ///< h
  std::vector<double> cpt_s, cpt_f;
  /// Autoregressive emissions when not empty: next_s[r * K + p][y] = P(y_t = y | y_t-1 = p,
  /// its run in class r, S), K symbols, r the class of run_bins (lower edges) holding the
  /// length of the run y_t-1 ends.
  std::vector<std::vector<double>> next_s, next_f;
  std::vector<int> run_bins{1};
  double evidence_weight = 1.0;  ///< w: exact-mode emission factors are P(.)^w
};

/// The exact-mode emission factor of tick t of an action's symbols y: P(y_t | x)^w, or
/// P(y_t | y_t-1, the class of its run, x)^w under autoregressive emissions past the first
/// tick. A tempered likelihood, not normalised over y for w < 1.
inline double Emission(const ChainParams& c, int x, const std::vector<int>& y, std::size_t t) {
  const auto k = static_cast<std::size_t>(y[t]);
  if (c.next_s.empty() || t == 0) {
    return std::pow(x == kFailure ? c.cpt_f[k] : c.cpt_s[k], c.evidence_weight);
  }
  int run = 1;  // ticks of the run y[t - 1] ends, within the action
  while (run < static_cast<int>(t) && y[t - 1 - static_cast<std::size_t>(run)] == y[t - 1]) ++run;
  std::size_t r = 0;  // the last class whose lower edge the run reaches
  for (std::size_t b = 0; b < c.run_bins.size(); ++b) {
    if (run >= c.run_bins[b]) r = b;
  }
  const std::size_t row = r * c.cpt_s.size() + static_cast<std::size_t>(y[t - 1]);
  return std::pow(x == kFailure ? c.next_f[row][k] : c.next_s[row][k], c.evidence_weight);
}

/// Upper transition A(k, z).
inline double UpperA(const ChainParams& c, int k, int z) {
  if (k == kSuccess) return z == kFailure ? c.onset : 1.0 - c.onset;
  return z == kSuccess ? c.recovery : 1.0 - c.recovery;
}

/// The unconditioned fresh-onset chain: x_1 ~ [1-h, h], B = [[1-h, h], [0, 1]].
inline double FreshChainProb(double h, const std::vector<int>& x) {
  double p = x[0] == kFailure ? h : 1.0 - h;
  for (std::size_t t = 1; t < x.size(); ++t) {
    if (x[t - 1] == kSuccess) {
      p *= x[t] == kFailure ? h : 1.0 - h;
    } else {
      p *= x[t] == kFailure ? 1.0 : 0.0;
    }
  }
  return p;
}

/// P(x_T = F) of the fresh chain, by enumeration of its 2^T paths (not the
/// closed form 1 - (1-h)^T, so that too is checked).
inline double FreshChainEndInFailure(double h, int T) {
  double p = 0.0;
  ForEachPath(2, T, [&](const std::vector<int>& x) {
    if (x.back() == kFailure) p += FreshChainProb(h, x);
  });
  return p;
}

/// P(x | z_prev, z) of the child HMM, by its definition. p_end_f is P(x_T = F) of
/// the fresh chain (only used for S -> F).
inline double ChildPathProb(const ChainParams& c, int z_prev, int z, const std::vector<int>& x,
                            double p_end_f) {
  if (x.empty()) return 1.0;
  const auto all = [&](int v) { return std::all_of(x.begin(), x.end(), [v](int xi) { return xi == v; }); };
  if (z == kSuccess) return all(kSuccess) ? 1.0 : 0.0;
  if (z_prev == kFailure) return all(kFailure) ? 1.0 : 0.0;
  if (x.back() != kFailure) return 0.0;
  return FreshChainProb(c.tick_onset, x) / p_end_f;
}

/// Upper joint weights W[zmask] = P(z_0..z_K, y) summed over every lower path,
/// zmask bit 0 = z_0, bit n = z_n. q0 = P(z_0). first_via_prior: node 1 is drawn
/// from [1-prior, prior] (fresh plan) instead of A(z_0, .). Exact vertical mode,
/// tick emission factors Emission(c, x_t, y_t-1, y_t).
///
/// Enumerates every (z, x_1..x_K) jointly: no factorisation over nodes, so this
/// is the literal sum over all joint assignments.
///
/// `node_emissions` (per-action tables): when not empty, node n's ticks are scored with
/// node_emissions[n-1]'s tables and weight, and it is entered with that one's onset and
/// recovery (the rest of the chain is c's).
inline std::vector<double> EnumerateHhmmExact(const ChainParams& c, const std::array<double, 2>& q0,
                                              bool first_via_prior,
                                              const std::vector<std::vector<int>>& nodes,
                                              const std::vector<ChainParams>& node_emissions = {}) {
  assert(node_emissions.empty() || node_emissions.size() == nodes.size());
  const int K = static_cast<int>(nodes.size());
  int total_ticks = 0;
  std::vector<double> p_end_f(nodes.size(), 1.0);
  for (int n = 0; n < K; ++n) {
    const int T = static_cast<int>(nodes[static_cast<std::size_t>(n)].size());
    total_ticks += T;
    if (T > 0) p_end_f[static_cast<std::size_t>(n)] = FreshChainEndInFailure(c.tick_onset, T);
  }
  assert(total_ticks < 30);
  std::vector<double> W(std::size_t{1} << (K + 1), 0.0);
  std::vector<std::vector<int>> x(nodes.size());
  for (std::size_t zmask = 0; zmask < W.size(); ++zmask) {
    const auto zbit = [&](int n) { return static_cast<int>((zmask >> n) & 1u); };
    double upper = q0[static_cast<std::size_t>(zbit(0))];
    for (int n = 1; n <= K; ++n) {
      const int z = zbit(n);
      if (n == 1 && first_via_prior) {
        upper *= z == kFailure ? c.prior : 1.0 - c.prior;
      } else {
        upper *= UpperA(node_emissions.empty() ? c : node_emissions[static_cast<std::size_t>(n - 1)], zbit(n - 1), z);
      }
    }
    if (upper == 0.0) continue;
    double sum = 0.0;
    for (std::uint64_t xmask = 0; xmask < (std::uint64_t{1} << total_ticks); ++xmask) {
      double p = upper;
      int bit = 0;
      for (int n = 1; n <= K && p > 0.0; ++n) {
        const std::vector<int>& y = nodes[static_cast<std::size_t>(n - 1)];
        std::vector<int>& xn = x[static_cast<std::size_t>(n - 1)];
        xn.resize(y.size());
        for (std::size_t t = 0; t < y.size(); ++t) xn[t] = static_cast<int>((xmask >> bit++) & 1u);
        p *= ChildPathProb(c, zbit(n - 1), zbit(n), xn, p_end_f[static_cast<std::size_t>(n - 1)]);
        const ChainParams& em = node_emissions.empty() ? c : node_emissions[static_cast<std::size_t>(n - 1)];
        for (std::size_t t = 0; t < y.size(); ++t) p *= Emission(em, xn[t], y, t);
      }
      sum += p;
    }
    W[zmask] = sum;
  }
  return W;
}

/// The same in paper mode: evidence e_n(z_n-1, z_n) = min_t P(y_t | z_n) (1 for
/// an action without ticks, never tempered); there are no lower latents to enumerate.
inline std::vector<double> EnumerateHhmmPaper(const ChainParams& c, const std::array<double, 2>& q0,
                                              bool first_via_prior,
                                              const std::vector<std::vector<int>>& nodes) {
  const int K = static_cast<int>(nodes.size());
  std::vector<double> W(std::size_t{1} << (K + 1), 0.0);
  for (std::size_t zmask = 0; zmask < W.size(); ++zmask) {
    const auto zbit = [&](int n) { return static_cast<int>((zmask >> n) & 1u); };
    double p = q0[static_cast<std::size_t>(zbit(0))];
    for (int n = 1; n <= K; ++n) {
      const int z = zbit(n);
      p *= (n == 1 && first_via_prior) ? (z == kFailure ? c.prior : 1.0 - c.prior)
                                       : UpperA(c, zbit(n - 1), z);
      double e = 1.0;
      for (int y : nodes[static_cast<std::size_t>(n - 1)]) {
        e = std::min(e, z == kFailure ? c.cpt_f[static_cast<std::size_t>(y)]
                                      : c.cpt_s[static_cast<std::size_t>(y)]);
      }
      p *= e;
    }
    W[zmask] = p;
  }
  return W;
}

/// Summaries of upper joint weights over nodes first..K (1-based).
struct UpperSummary {
  double total = 0.0;
  std::vector<double> p_failure;  ///< P(z_n = F | y), n = first..K
  double max_weight = 0.0;        ///< max over z_1..z_K of sum over z_0 of W
};

inline UpperSummary Summarise(const std::vector<double>& W, int K, int first = 1) {
  UpperSummary s;
  s.p_failure.assign(static_cast<std::size_t>(K - first + 1), 0.0);
  for (std::size_t zmask = 0; zmask < W.size(); ++zmask) {
    s.total += W[zmask];
    if ((zmask & 1u) == 0) s.max_weight = std::max(s.max_weight, W[zmask] + W[zmask | 1u]);
    for (int n = first; n <= K; ++n) {
      if ((zmask >> n) & 1u) s.p_failure[static_cast<std::size_t>(n - first)] += W[zmask];
    }
  }
  for (double& p : s.p_failure) p /= s.total;
  return s;
}

/// Sum over z_0 of W(z_0, labels): the weight of a labelling of z_1..z_K (z_0,
/// the belief carried from the previous plan, is marginalised, not labelled).
inline double WeightOfLabels(const std::vector<double>& W, const std::vector<int>& labels) {
  std::size_t mask = 0;
  for (std::size_t n = 0; n < labels.size(); ++n) {
    if (labels[n] == kFailure) mask |= std::size_t{1} << (n + 1);
  }
  return W[mask] + W[mask | 1u];
}

// ---------------------------------------------------------------------------
// Driving the Gripper model with chosen symbols.

/// Observation and expectation that make GripperFeature return `symbol`.
inline void GripperTick(int symbol, const FeatureParams& fp, double time_s, Observation* obs,
                        Expectation* expect) {
  *obs = Observation{};
  *expect = Expectation{};
  obs->time_s = time_s;
  switch (symbol) {
    case kGripperIdle:
      expect->holding = kNoObject;
      break;
    case kGripperHolding:
      expect->holding = 0;
      obs->handempty = false;
      obs->holding = 0;
      obs->grip_force_N = fp.min_grip_force_N + 1.0;
      break;
    case kGripperWeak:
      expect->holding = 0;
      obs->handempty = false;
      obs->holding = 0;
      obs->grip_force_N = 0.5 * fp.min_grip_force_N;
      break;
    case kGripperClosedEmpty:
      expect->holding = 0;
      obs->handempty = true;
      obs->finger_gap_m = 0.5 * fp.closed_gap_m;
      break;
    case kGripperOffCommand:  // open fingers held at 8 cm, shut
      expect->holding = kNoObject;
      expect->finger_gap_m = 0.08;
      obs->finger_gap_m = 0.0;
      break;
    default:  // kGripperEmpty
      expect->holding = 0;
      obs->handempty = true;
      obs->finger_gap_m = fp.closed_gap_m + 0.04;
      break;
  }
}

}  // namespace faultline::isolation::testing
