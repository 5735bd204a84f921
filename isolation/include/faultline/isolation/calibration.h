#pragma once
/// @file
/// Estimating the isolator's CPTs and rates from labelled executions, as the
/// paper derives its observation probabilities from sensor statistics: counts of
/// (latent, symbol) per model type, of upper-level transitions between related
/// actions and of within-action fault onsets, turned into probabilities with
/// additive (Laplace) smoothing. Every estimate reports how many samples it rests on.

#include <array>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "faultline/isolation/params.h"

namespace faultline::isolation {

/// Ticks of one model type within one action.
struct ActionTickCounts {
  std::array<std::vector<double>, 2> emissions;  ///< [z][y], as TypeCounts::emissions
  std::array<std::vector<std::vector<double>>, 2> next;  ///< as TypeCounts::next
  double runs = 0.0;                              ///< as TypeCounts::runs
  /// Detections whose failed action was this one, as TypeCounts::detection.
  std::array<std::map<std::string, double>, 2> detection;
  /// transitions_into[a][b]: related actions with latent b after one with latent a, this
  /// action the later (AddNodeTransition with an action name).
  std::array<std::array<double, 2>, 2> transitions_into{};
};

/// Sufficient statistics for one model type.
struct TypeCounts {
  /// emissions[z][y]: ticks with latent z (0 = success, 1 = failure) and symbol y.
  std::array<std::vector<double>, 2> emissions;
  /// next[z][(d - 1) * K + p][y]: ticks after an action's first with latent z, symbol y and
  /// previous symbol p whose run had lasted d ticks, d from 1 to kMaxRunClassEdge (longer runs
  /// counted as kMaxRunClassEdge), K symbols: the autoregressive emissions, whose run classes
  /// (IsolatorParams::run_bins) group them.
  std::array<std::vector<std::vector<double>>, 2> next;
  /// Ticks that start a run of identical symbols (pooled over both latents):
  /// ticks / runs is the mean run length, its inverse the evidence weight.
  double runs = 0.0;
  /// The same ticks by the action they fell in (AddTick with an action name).
  std::map<std::string, ActionTickCounts> by_action;
  /// first[z]: first related action of a plan with latent z (the prior).
  std::array<double, 2> first{};
  /// transitions[a][b]: consecutive related actions with latents a -> b (A).
  std::array<std::array<double, 2>, 2> transitions{};
  /// Within actions whose node fails after a success: ticks that stay success
  /// (no onset yet) and ticks at which the fault starts (B's hazard).
  double onset_stay = 0.0;
  double onset_start = 0.0;
  /// detection[z][check]: detected failures whose failed action had latent z for this
  /// model, by the monitor's check that found them.
  std::array<std::map<std::string, double>, 2> detection;
};

/// How many samples one estimated distribution rests on.
struct EstimateSupport {
  std::string field;  ///< e.g. "models.vision.cpt.failure"
  double samples = 0.0;
};

class CalibrationCounts {
 public:
  CalibrationCounts();

  /// One perception tick of a related action: the model's symbol, its true latent and the
  /// symbol of the action's previous tick (-1 for the action's first tick), whose run of
  /// identical symbols within the action had lasted `previous_run_length` ticks (>= 1 after
  /// the first tick; ignored on it). A tick starts a run when it is the first or its symbol
  /// differs from the previous. A non-empty `action` (the action's name, "pick-up") also
  /// counts it for that action.
  void AddTick(FailureType type, int latent, int symbol, int previous_symbol, const std::string& action = "",
               int previous_run_length = 1);
  /// The latent of the first related action of a plan.
  void AddFirstNode(FailureType type, int latent);
  /// Latents of two consecutive related actions; a non-empty `action` (the later one's name)
  /// also counts it for that action.
  void AddNodeTransition(FailureType type, int from_latent, int to_latent, const std::string& action = "");
  /// One tick of an action whose fault starts within it: `started` is true at the
  /// onset tick, false for the success ticks before it (ticks after it are not counted).
  void AddOnsetTick(FailureType type, bool started);
  /// A detected failure: the model's latent at the failed action and the check that found it.
  /// A non-empty `action` (the failed action's name) also counts it for that action.
  void AddDetection(FailureType type, int latent, const std::string& check, const std::string& action = "");

  void Merge(const CalibrationCounts& other);
  const TypeCounts& counts(FailureType type) const {
    return counts_[static_cast<std::size_t>(type)];
  }

 private:
  std::array<TypeCounts, kNumFailureTypes> counts_;
};

struct CalibrationResult {
  IsolatorParams params;
  std::vector<EstimateSupport> support;
};

/// Replaces `base`'s priors, transitions, tick hazards and CPTs by smoothed
/// estimates (count + pseudocount) / (total + k * pseudocount). The emission model is
/// `base`'s: under independent emissions each evidence weight becomes runs / ticks
/// (1 / mean run length, unsmoothed; its support is the ticks); under autoregressive
/// ones the next-symbol tables are estimated per previous symbol the same way (a row
/// without samples takes the smoothed CPT), and each run class's row (base.run_bins)
/// smoothed towards it, (n_r(y) + s P(y)) / (n_r + s) with s = k * pseudocount (the
/// Laplace estimate's k * pseudocount observations), so a class with few samples keeps
/// close to the first-order row; every evidence weight is 1, as the tables model the
/// persistence the weight stood in for. An estimate with no samples
/// at all keeps `base`'s value (and reports 0 samples). With base.detection_checks, the
/// check tables are estimated the same way over those checks (a counted check not in the
/// list throws std::invalid_argument: the base's alphabet must cover the monitor's). The relation table, mode, threshold and feature tolerances are kept. Throws
/// std::invalid_argument for a negative or non-finite pseudocount.
///
/// With `tie_no_evidence`, each type's "no evidence" symbol (index 0 of every alphabet:
/// unobserved, idle, no_reference) gets one probability under both latents, the pooled
/// estimate, and the other symbols of each row are rescaled to fill the rest: its
/// likelihood ratio is 1. How often a model has nothing to look at depends on how an
/// episode unfolds (which action ran, where the robot stood), not on the sensor; left
/// free, a per-tick ratio of that symbol compounds over hundreds of ticks into belief.
/// Under autoregressive emissions the same holds for each next-symbol row's entry of
/// that symbol (entering "no evidence" from any previous symbol).
///
/// With `by_action`, every action the relation table relates to a type and whose ticks
/// were counted gets its own tables (FailureModelParams::by_action): evidence weight runs /
/// ticks of that action (1 under autoregressive emissions), and CPTs smoothed towards the
/// type's pooled ones, (n_a(x, y) + s P(y | x)) / (n_a(x) + s) with s = k * pseudocount / w:
/// the k * pseudocount observations of the Laplace estimate, counted in runs (1 / w ticks
/// each, w the type's evidence weight), so an action with few runs keeps close to the
/// pooled table; under autoregressive emissions each next-symbol row the same way towards
/// the type's row, with s = k * pseudocount. An action with counted transitions into it from
/// a success also gets its own onset, (n_a(S -> F) + s onset) / (n_a(S -> .) + s) with s = 2 *
/// pseudocount (the Laplace estimate's two pseudo-observations) towards the type's. The no-evidence symbol is tied within each
/// action's pair as above. With base.detection_checks, an action that failed in a counted
/// detection also gets its own check tables, smoothed the same way towards the type's with
/// s = (number of checks) * pseudocount detections. Without it the result has no
/// per-action tables.
CalibrationResult Calibrate(const CalibrationCounts& counts, const IsolatorParams& base,
                            double pseudocount = 1.0, bool tie_no_evidence = false, bool by_action = false);

/// Platt's objective for a probability map (ProbabilityMap) on labelled scores: the
/// cross-entropy sum_i -[t_i log q_i + (1 - t_i) log(1 - q_i)], q_i the map of scores[i],
/// with Platt's smoothed targets t = (N+ + 1) / (N+ + 2) for label 1 and 1 / (N- + 2) for
/// label 0 (N+, N- the label counts), which keep the optimum finite when the scores
/// separate the labels. Exposed for tests.
double ProbabilityMapLoss(const ProbabilityMap& map, std::span<const double> scores, std::span<const int> labels);

/// The map minimising ProbabilityMapLoss (Platt 1999): Newton's method on the convex loss,
/// each step halved until the loss does not rise. `labels` are 0 (the model was not a
/// cause) or 1, one per score in [0, 1]. nullopt when the data cannot fix a ranking-keeping
/// map: no label of one kind, fewer than two distinct logits (within kMapLogitLimit), or an
/// optimum with slope <= 0 (scores that rank causes no higher than the others). Throws
/// std::invalid_argument when the sizes differ or a label is not 0 or 1.
std::optional<ProbabilityMap> FitProbabilityMap(std::span<const double> scores, std::span<const int> labels);

}  // namespace faultline::isolation
