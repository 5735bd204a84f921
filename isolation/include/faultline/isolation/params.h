#pragma once
/// @file
/// Parameters of the isolator: the action-failure relation table (the paper's
/// Table 1, as data), each failure model's prior, upper-level transition rates,
/// lower-level onset hazard and CPTs, the vertical-transition mode and the
/// isolation threshold. Plain structs; the YAML loader is faultline::isolation_yaml.

#include <array>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "faultline/isolation/features.h"

namespace faultline::isolation {

/// Latent values at every node of a failure model.
enum Latent : int { kSuccess = 0, kFailure = 1 };

/// How a finished action's lower chain becomes evidence for its upper node.
enum class VerticalMode {
  /// Altan & Sariel-Talay 2014: the minimum observation probability over the
  /// action's interval, per latent value. Scores, not likelihoods.
  kPaper,
  /// The interval's likelihood under the child HMM entered from the parent's
  /// transition (forward algorithm): true HHMM posteriors.
  kExact,
};

/// "paper" or "exact".
std::string_view VerticalModeKey(VerticalMode mode);

/// How the lower level scores a tick's symbol y_t given its latent x_t.
enum class EmissionModel {
  /// Independent ticks: b_x(y_t) = P(y_t | x_t)^w (w = evidence_weight, a tempered
  /// composite likelihood).
  kIndependent,
  /// Autoregressive on the symbol and its run: b_x(y_t) = P(y_t | y_t-1, r_t-1, x_t)^w from
  /// the second tick of an action on, P(y_1 | x_1)^w for its first, where r_t-1 is the class
  /// (IsolatorParams::run_bins) of the length of the run of identical symbols that y_t-1
  /// ends (counted within the action). With one class this is the first-order chain
  /// P(y_t | y_t-1, x_t); with several it is a semi-Markov model of the symbol runs: whether
  /// a run ends depends on how long it has lasted (a discrete hazard, constant within a
  /// class), and which symbol follows on the one it ends. A run of one symbol is cheap under
  /// both latents; how long runs last, and how they end, carries the evidence. Perception
  /// symbols persist for dozens of ticks, which the independent model can only temper away.
  kAutoregressive,
};

/// "independent" or "autoregressive".
std::string_view EmissionModelKey(EmissionModel model);

/// One related model of an action: a type and, for per-object types, which of the
/// action's arguments (0-based) names the object.
struct Relation {
  FailureType type = FailureType::kVision;
  int argument = -1;  ///< -1 for robot- and world-level models
};

/// The tables of one model type within one action: the emissions of the child HMM of that
/// action's upper nodes (its own CPTs and evidence weight, and next-symbol tables under
/// autoregressive emissions), its detection tables and the onset into its nodes. What a
/// symbol means depends on what the robot does: during the diagnostic look (`observe`) the
/// robot stands still and looks where the objects should be, during a stack it moves one
/// of them on purpose.
struct ActionEmissions {
  double evidence_weight = 1.0;
  std::vector<double> cpt_success;
  std::vector<double> cpt_failure;
  /// P(check | latent) of the monitor's detection when this action is the failed one, over
  /// IsolatorParams::detection_checks; empty: the type's check tables. Which check finds a
  /// failure depends on the action as much as on the cause (`held` only fires while
  /// something should be in the hand).
  std::vector<double> check_success;
  std::vector<double> check_failure;
  /// Autoregressive emissions only: the action's own next-symbol tables, laid out as
  /// FailureModelParams::next_success (required there, empty under independent emissions).
  std::vector<std::vector<double>> next_success;
  std::vector<std::vector<double>> next_failure;
  /// P(failure at this action | success at the previous related one): the upper transition
  /// into this action's nodes; unset, the type's `onset`. How often a fault starts depends on
  /// what the robot does meanwhile: during the diagnostic look, a second or two after another
  /// failure, hardly ever.
  std::optional<double> onset;
};

/// Parameters of one failure model type (shared by all its instances).
struct FailureModelParams {
  /// P(z = failure) at the first related action of a plan.
  double prior_failure = 0.05;
  /// Upper transition A: P(failure at the next related action | success now).
  double onset = 0.05;
  /// Upper transition A: P(success at the next related action | failure now).
  /// Persistent hardware faults have recovery ~ 0.
  double recovery = 0.1;
  /// Lower transition B: per-tick P(fault starts | no fault yet), within an action
  /// whose node is in failure but whose predecessor was not.
  double tick_onset = 0.2;
  /// Evidence weight w in (0, 1]: each tick's log-emission log P(y_t | x_t) is
  /// multiplied by w, a tempered (composite) likelihood P(y_t | x_t)^w. Perception
  /// ticks are not independent: a symbol persists for L ticks on average (an object
  /// stays displaced for dozens of ticks), so w = 1/L counts each run of identical
  /// symbols about once. w = 1 is the independent-tick model. Paper mode's minimum
  /// observation probability is not tempered.
  double evidence_weight = 1.0;
  /// Emission CPTs over the type's alphabet (features.h): P(symbol | success) and
  /// P(symbol | failure). Each sums to 1.
  std::vector<double> cpt_success;
  std::vector<double> cpt_failure;
  /// Autoregressive emissions only (empty otherwise): next_success[r * K + p][y] =
  /// P(y_t = y | y_t-1 = p, its run in class r, x_t = success), one distribution per run
  /// class r (IsolatorParams::run_bins) and previous symbol p (K symbols), and next_failure
  /// the same under failure. The first tick of an action uses the CPTs above.
  std::vector<std::vector<double>> next_success;
  std::vector<std::vector<double>> next_failure;
  /// The monitor's detection as evidence (empty without IsolatorParams::detection_checks):
  /// check_success[c] = P(check c found the failure | this model did not fail at the failed
  /// action), check_failure[c] the same given it did, over detection_checks.
  std::vector<double> check_success;
  std::vector<double> check_failure;
  /// Per-action tables: an action listed here scores its ticks with its own tables (and is
  /// entered with its own onset, when it has one); every other related action with cpt_*,
  /// next_*, evidence_weight and onset above. Paper mode's minimum observation probability
  /// always reads cpt_*, and its upper chain the type's onset (the paper has one table per
  /// model).
  std::map<std::string, ActionEmissions> by_action;
};

/// The parameter file's version: 2 since the gripper symbol closed_empty (version 1 files
/// have four gripper symbols and are refused with a message saying so).
inline constexpr int kParamsVersion = 2;

/// A map from an isolator's score to a calibrated probability (Platt 1999):
/// sigmoid(slope * logit(p) + intercept), the logit read within +-kMapLogitLimit. With
/// `conditioned`, the scores of an isolation that followed a detection are first conditioned
/// on its meaning that some model failed: p_i / (1 - prod_j (1 - p_j)) over the episode's
/// models, the rule exact mode applies to its own score (ModelBelief::probability), for
/// isolators whose scores are each model's belief on its own evidence (paper, flat). Both
/// steps keep the order of an episode's candidates. The identity (slope 1, intercept 0, not
/// conditioned) returns p itself. `calibrate` fits one per isolator on the calibration
/// campaign (isolation::FitProbabilityMap); the isolators' rules (ranking, threshold) read
/// their own scores, the map only states them as frequencies.
struct ProbabilityMap {
  double slope = 1.0;
  double intercept = 0.0;
  bool conditioned = false;

  bool operator==(const ProbabilityMap&) const = default;
};

/// |logit p| the map reads at most: logit(1 - 1e-6). A score closer to 0 or 1 than a
/// millionth carries no more certainty through the map (an isolator's saturated 1.0 is a
/// rounding of its log-odds, not a measured frequency).
inline constexpr double kMapLogitLimit = 13.815509557963774;

/// logit(p) = log(p / (1 - p)) within +-kMapLogitLimit, p clamped to [0, 1]: what a map reads.
double ProbabilityMapLogit(double p);

/// The calibrated probability of score p (in [0, 1]) under `map`'s sigmoid (its
/// `conditioned` step is not applied: see CalibratedProbabilities).
double ApplyProbabilityMap(const ProbabilityMap& map, double p);

/// p_i / (1 - prod_j (1 - p_j)), capped at 1: one isolation's scores conditioned on some model
/// having failed; the scores themselves when none can have (every p_j = 0).
std::vector<double> ConditionOnAFailure(std::span<const double> scores);

/// The calibrated probabilities of one isolation's scores (every model it lists) under `map`:
/// conditioned first when the map is and the isolation followed a detection.
std::vector<double> CalibratedProbabilities(const ProbabilityMap& map, std::span<const double> scores,
                                            bool detected);

/// The isolators that read these parameters, as files and records name them.
inline constexpr std::array<std::string_view, 3> kMappedIsolators = {"exact", "paper", "flat"};

/// One map per isolator of kMappedIsolators.
struct ProbabilityMaps {
  ProbabilityMap exact, paper, flat;

  /// The map of isolator `name`; nullptr for a name outside kMappedIsolators.
  const ProbabilityMap* Find(std::string_view name) const;
  ProbabilityMap* Find(std::string_view name) {
    return const_cast<ProbabilityMap*>(static_cast<const ProbabilityMaps*>(this)->Find(name));
  }

  bool operator==(const ProbabilityMaps&) const = default;
};

struct IsolatorParams {
  int version = kParamsVersion;
  VerticalMode mode = VerticalMode::kExact;
  /// The lower level's emission model (exact mode and the flat baseline; paper mode's
  /// minimum observation probability always reads the CPTs).
  EmissionModel emissions = EmissionModel::kIndependent;
  /// Autoregressive emissions: the classes of run length the next-symbol tables condition
  /// on, by their lower edges in ticks, strictly increasing from 1 and at most
  /// kMaxRunClassEdge: class r holds runs of run_bins[r] up to run_bins[r + 1] - 1 ticks,
  /// the last class every longer run. {1}: one class, the first-order chain.
  std::vector<int> run_bins{1};
  /// isolateModels returns a model when a failure-labelled node has at least this
  /// posterior probability.
  double threshold = 0.5;
  /// Carry each model's end-of-plan belief into the next plan (persistent faults).
  bool carry_belief = true;
  /// The monitor's checks that can find a failure (its alphabet, e.g. effect, pose, held,
  /// grip, still, seen). Which one found it is one more observation of the failed action's
  /// node of every related model (ObserveDetection), with the models' check_* tables. Empty:
  /// the detection carries no evidence.
  std::vector<std::string> detection_checks;
  FeatureParams features;
  /// action name -> related models (Table 1).
  std::map<std::string, std::vector<Relation>> relations;
  /// Indexed by FailureType.
  std::array<FailureModelParams, kNumFailureTypes> models;
  /// The flat-HMM baseline spreads each model's per-action onset and recovery
  /// rates over this many perception ticks (about 2 s of a 10 Hz camera).
  double flat_ticks_per_action = 20.0;
  /// Score -> calibrated probability per isolator (identity unless calibrated).
  ProbabilityMaps probability_maps;
};

/// The largest lower edge of a run-length class: calibration counts runs up to this length
/// one by one and longer ones together.
inline constexpr int kMaxRunClassEdge = 64;

/// Throws std::invalid_argument ("run_bins must ...") unless the lower edges start at 1,
/// increase strictly and stay within kMaxRunClassEdge.
void ValidateRunBins(const std::vector<int>& run_bins);

/// The class (index into run_bins) of a run of `run_length` >= 1 ticks.
int RunClass(const std::vector<int>& run_bins, int run_length) noexcept;

/// Throws std::invalid_argument naming the offending field (e.g.
/// "models.vision.cpt_failure sums to 0.9, not 1") when a probability is outside
/// [0, 1] or not finite, a CPT has the wrong size or does not sum to 1, a
/// relation's argument is out of range, the threshold or an evidence weight is
/// outside (0, 1], run_bins are not strictly increasing from 1 up to kMaxRunClassEdge, or
/// the next-symbol tables (the type's and every per-action one) are missing or malformed
/// under autoregressive emissions (or present under independent ones), a detection check
/// is empty or listed twice, a model's check tables do not match detection_checks, or a
/// per-action table names an action the relation table does not relate to the model or
/// is malformed, or a probability map's slope is
/// not positive and finite or its intercept not finite.
void ValidateParams(const IsolatorParams& params);

/// Tolerance on CPT sums: values written with 12 significant digits pass.
inline constexpr double kProbabilitySumTolerance = 1e-9;

}  // namespace faultline::isolation
