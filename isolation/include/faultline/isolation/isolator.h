#pragma once
/// @file
/// Parallel hierarchical HMMs for failure isolation (Altan & Sariel-Talay 2014,
/// Algorithms 1 and 2), one per failure hypothesis instance, in a Model/Data split:
/// IsolatorModel is validated once and immutable; IsolatorState is the per-episode
/// mutable data, preallocated so that the per-tick Update allocates nothing.
///
/// Generative model of one instance i (all arithmetic in log space):
///  - Upper level: one node n = 1..K per plan step related to i, latent
///    z_n in {S, F}. A virtual predecessor z_0 holds the belief carried from the
///    previous plan (or "success" in a fresh plan, with P(z_1 = F) = prior).
///    P(z_n | z_n-1) = A_a with A_a(S,F) = onset of node n's action a (its by_action
///    onset, else the type's; paper mode always the type's, the paper's one A per model),
///    A_a(F,S) = recovery.
///  - Lower level: one tick t = 1..T_n while the related action runs, latent x_t,
///    symbol y_t = features_i(Observation, Expectation). Emissions (params.emissions):
///      independent:    b_x(y_t) = P(y_t | x_t)^w from the CPTs;
///      autoregressive: b_x(y_1) = P(y_1 | x_1)^w, b_x(y_t) = P(y_t | y_t-1, r_t-1, x_t)^w
///                      for t > 1, r_t-1 the run-length class of the run y_t-1 ends
///                      (params.run_bins; one class: first order). The previous symbols
///                      of the same action are observed, so the chain stays a two-state
///                      HMM with tick-dependent emissions.
///    w = evidence_weight tempers the evidence (a composite likelihood: under
///    independent emissions w = 1 / mean run length counts each run of identical
///    symbols about once; autoregressive emissions model the persistence, w = 1).
///    The tables and w are the action's own when the model lists it under by_action:
///    each upper node's child HMM then emits as its action does, P_a(y_t | ...)^w_a.
///    Child HMM entered from the parent transition (z_n-1 -> z_n):
///      z_n = S             : x_t = S for every tick;
///      z_n-1 = F, z_n = F  : x_t = F for every tick (an active fault stays active);
///      z_n-1 = S, z_n = F  : a new fault starts at some tick: x_1 ~ [1-h, h],
///                            B = [[1-h, h], [0, 1]], conditioned on x_T = F,
///                            h = tick_onset.
///  - Vertical transition (end of the action), evidence e_n(z_n-1, z_n):
///      exact: the (tempered) likelihood of y_1..T given z_n-1, z_n under the
///             child HMM (forward algorithm);
///      paper: min_t P(y_t | z_n), the paper's minimum observation probability
///             (untempered, as the paper defines it).
///  - The detection: the check c that found the failure is observed at the failed
///    action's node, P(c | z_n) (params.detection_checks; exact mode and flat baseline),
///    from the failed action's own check tables when it has them (by_action).
///  - On a failure: forward-backward over the upper chain gives P(z_n = F | y)
///    (exact posteriors of the tempered model in exact mode), Viterbi labels the
///    nodes (the MAP of z_1..z_K with z_0 summed out), and a model is a candidate
///    when a failure-labelled node has P(z_n = F | y) >= threshold.

#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "faultline/isolation/features.h"
#include "faultline/isolation/log_math.h"
#include "faultline/isolation/observation.h"
#include "faultline/isolation/params.h"

namespace faultline::isolation {

/// One failure hypothesis: Vision(o) for each object, Gripper(Robot),
/// Localization(Robot), ExternalEvent.
struct ModelInstance {
  FailureType type = FailureType::kVision;
  int object = kNoObject;  ///< for Vision(o); kNoObject otherwise
  std::string name;        ///< "Vision(red_box)", "Gripper(Robot)", ...
};

/// Upper nodes an instance holds in one plan unless the model is told otherwise. An
/// action adds at most one node to an instance, so a plan of at most this many actions
/// always fits; the scenario and trace loaders refuse longer plans.
inline constexpr int kDefaultMaxNodes = 256;

/// The immutable, validated model: parameters, object names, instances, and the
/// log-space tables the per-tick update reads.
class IsolatorModel {
 public:
  /// Throws std::invalid_argument for invalid parameters (ValidateParams), an
  /// empty or duplicated object name, or max_nodes < 1.
  IsolatorModel(IsolatorParams params, std::vector<std::string> object_names,
                int max_nodes = kDefaultMaxNodes);

  const IsolatorParams& params() const { return params_; }
  const std::vector<std::string>& object_names() const { return object_names_; }
  const std::vector<ModelInstance>& instances() const { return instances_; }
  int num_instances() const { return static_cast<int>(instances_.size()); }
  /// Upper nodes an instance can hold in one plan (plan length bound).
  int max_nodes() const { return max_nodes_; }

  /// Object index of `name`, or kNoObject.
  int ObjectIndex(std::string_view name) const;
  /// Instance index of (type, object); object is ignored for robot-level types.
  int InstanceIndex(FailureType type, int object = kNoObject) const;

  /// Appends to `out` the instances the relation table links to `action` whose
  /// object arguments are `args` (object indices; kNoObject for a non-object
  /// argument such as a location). Throws std::invalid_argument naming the action
  /// when it is not in the table or a related argument is missing or not an object.
  void RelatedInstances(const std::string& action, std::span<const int> args,
                        std::vector<int>* out) const;

  /// log P(y | S) and log P(y | F) for a type and symbol (untempered).
  double log_emission_success(FailureType t, int y) const { return tables(t).log_cpt_s[y]; }
  double log_emission_failure(FailureType t, int y) const { return tables(t).log_cpt_f[y]; }

  /// The emission model's log-factors in one action (exact lower chain and flat baseline),
  /// tempered by w = evidence_weight: w * log P(y_1 | x) for an action's first tick, and
  /// log_next_*[Tables::NextIndex(p, d, y)] = w * log P(y_t = y | y_t-1 = p, its run of d
  /// ticks, x) for the others (each row the CPT itself under independent emissions).
  struct Emissions {
    std::vector<double> log_first_s, log_first_f;
    std::vector<double> log_next_s, log_next_f;
    /// log P(check | x) of the monitor's detection when this action failed (empty without
    /// detection checks): the action's own check tables or the type's.
    std::vector<double> log_check_s, log_check_f;
  };

  /// Log-space tables of one type, precomputed from FailureModelParams.
  struct Tables {
    std::vector<double> log_cpt_s, log_cpt_f;  ///< log P(y | x): paper mode
    int num_symbols = 0;
    /// Indexed by action_id(): the action's own tables (by_action) or the type's.
    std::vector<Emissions> emissions;
    double log_stay = 0.0;     ///< log(1 - tick_onset)
    double log_start = 0.0;    ///< log(tick_onset)
    double tick_onset = 0.0;
    /// Indexed by action_id(): the upper transition A into a node of that action (exact mode).
    std::vector<std::array<std::array<double, 2>, 2>> log_a;
    std::array<std::array<double, 2>, 2> log_a_type{};  ///< the type's A (paper mode)
    std::array<std::array<double, 2>, 2> log_first{};  ///< z_0 -> z_1 in a fresh plan
    std::array<double, 2> log_flat_start{};             ///< flat baseline: P(x_1)
    std::array<std::array<double, 2>, 2> log_flat{};    ///< flat baseline: per tick
    /// run_class[d]: the class (IsolatorParams::run_bins) of a run of d ticks, d up to
    /// kMaxRunClassEdge (longer runs are in the last class).
    std::vector<int> run_class;
    /// Where Emissions::log_next_* holds symbol y after `previous`, whose run had lasted
    /// `run_length` >= 1 ticks.
    std::size_t NextIndex(int previous, int run_length, int y) const noexcept {
      const int r = run_class[static_cast<std::size_t>(std::min(run_length, kMaxRunClassEdge))];
      return static_cast<std::size_t>((r * num_symbols + previous) * num_symbols + y);
    }
  };
  const Tables& tables(FailureType t) const { return tables_[static_cast<std::size_t>(t)]; }
  /// Index of `action` among the relation table's actions (in key order), or -1.
  int action_id(std::string_view action) const;

 private:
  IsolatorParams params_;
  std::vector<std::string> action_names_;  // the relation table's keys, in order
  std::vector<std::string> object_names_;
  std::vector<ModelInstance> instances_;
  int max_nodes_;
  std::array<Tables, kNumFailureTypes> tables_;
};

/// One upper-level node: a related action and the evidence its lower chain sent up.
struct UpperNode {
  int action_index = -1;
  int action_id = -1;  ///< IsolatorModel::action_id of its action
  double start_time_s = 0.0;
  double end_time_s = 0.0;
  int num_ticks = 0;
  /// e(z_prev, z) in both vertical modes, so one run scores both.
  std::array<std::array<double, 2>, 2> log_evidence_exact{};
  std::array<std::array<double, 2>, 2> log_evidence_paper{};
  /// Lower-level Viterbi: MAP onset time of a fault starting in this action [s].
  double onset_time_s = 0.0;
};

/// Per-instance mutable data.
struct InstanceState {
  std::vector<UpperNode> nodes;  ///< capacity max_nodes, reserved once
  /// Belief over z_0 (log) and whether node 1 uses A (carried) or the prior.
  std::array<double, 2> log_q0{0.0, kLogZero};
  bool carried = false;
  // Lower-level accumulators of the open node.
  bool open = false;
  double sum_log_s = 0.0;  ///< all-success chain
  double sum_log_f = 0.0;  ///< active-fault chain
  double fwd_s = 0.0;      ///< fresh child forward log alpha_t(S)
  double fwd_f = 0.0;      ///< fresh child forward log alpha_t(F)
  double min_log_s = 0.0;  ///< paper mode running minima
  double min_log_f = 0.0;
  double vit_s = 0.0;      ///< lower Viterbi scores
  double vit_f = 0.0;
  double vit_onset_s = 0.0;
  int last_symbol = -1;    ///< symbol of the latest tick (for traces)
  int run_length = 0;      ///< ticks of the open node's run of last_symbol so far
  /// Nodes of this plan when the detection was observed (ObserveDetection), -1 before: the
  /// nodes after it (the diagnostic look) are evidence for the earlier ones, never a cause.
  int nodes_at_detection = -1;
  // Flat-HMM baseline: forward log alpha over every related tick of the episode.
  std::array<double, 2> flat_alpha{0.0, 0.0};
  int flat_ticks = 0;
};

/// Everything that changes during an episode. Construct once per model; reuse
/// across episodes with Reset().
class IsolatorState {
 public:
  explicit IsolatorState(const IsolatorModel& model);

  /// Forgets all plans and beliefs (a new episode).
  void Reset();

  const std::vector<InstanceState>& instances() const { return instances_; }
  /// Instances related to the running action.
  const std::vector<int>& active() const { return active_; }
  /// Instances related to the most recently ended action.
  const std::vector<int>& last_related() const { return last_related_; }
  bool in_action() const { return in_action_; }
  int num_plans() const { return num_plans_; }
  /// ObserveDetection was called in this plan: some model failed. (It marks every instance.)
  bool detected() const { return !instances_.empty() && instances_.front().nodes_at_detection >= 0; }

 private:
  friend void BeginPlan(const IsolatorModel&, IsolatorState*);
  friend void BeginAction(const IsolatorModel&, int, const std::string&, std::span<const int>,
                          double, IsolatorState*);
  friend void Update(const IsolatorModel&, const Observation&, const Expectation&,
                     IsolatorState*) noexcept;
  friend void UpdateSymbols(const IsolatorModel&, std::span<const int>, double, IsolatorState*);
  friend void EndAction(const IsolatorModel&, double, IsolatorState*);
  friend void ObserveDetection(const IsolatorModel&, std::string_view, IsolatorState*, int);

  std::vector<InstanceState> instances_;
  std::vector<int> active_;  // capacity num_instances, reserved once
  std::vector<int> last_related_;
  int action_id_ = -1;       // of the open action
  int last_action_id_ = -1;  // of the most recently ended action
  int last_action_index_ = -1;  // its plan index, start and end
  double last_start_s_ = 0.0;
  double last_end_s_ = 0.0;
  int action_index_ = -1;  // of the open action, and its start
  double action_start_s_ = 0.0;
  bool in_action_ = false;
  int num_plans_ = 0;
};

/// Starts a plan. With params.carry_belief, each instance's filtered belief at the
/// end of the previous plan becomes its z_0 and the first node is entered through
/// A; otherwise (and for the first plan) z_0 = S and P(z_1 = F) = prior.
void BeginPlan(const IsolatorModel& model, IsolatorState* state);

/// Algorithm 2's addNewState for the related instances (a new upper node each,
/// one even when the action names the same object twice) and extendPreviousState
/// for the others (no node, no evidence). Throws std::invalid_argument for an
/// unknown action, std::length_error when an instance's plan exceeds max_nodes,
/// std::logic_error when an action is open; a throw leaves the state unchanged.
void BeginAction(const IsolatorModel& model, int action_index, const std::string& action,
                 std::span<const int> object_args, double time_s, IsolatorState* state);

/// One perception tick: lower-level update (forward, Viterbi, paper minima) of
/// every active instance. Allocates nothing. Ticks outside an action are ignored.
void Update(const IsolatorModel& model, const Observation& obs, const Expectation& expect,
            IsolatorState* state) noexcept;

/// The same tick from symbols computed elsewhere (a record's features, a robot that
/// computes them itself): symbols[k] is the symbol of instance active()[k]. Throws
/// std::logic_error outside an action and std::invalid_argument for a wrong count or a
/// symbol outside its model's alphabet (the state is unchanged then). Allocates nothing.
void UpdateSymbols(const IsolatorModel& model, std::span<const int> symbols, double time_s,
                   IsolatorState* state);

/// Vertical transition: closes the open nodes with their evidence in both modes.
void EndAction(const IsolatorModel& model, double time_s, IsolatorState* state);

/// The monitor found the just-ended action failed with `check` (one of
/// params.detection_checks): one more observation of that action's node of every related
/// instance, P(check | z) (the action's own check tables when by_action gives them)
/// multiplied into its exact evidence e(., z), and into the flat
/// baseline's P(check | x_T) at its last tick. Paper mode's evidence is the paper's and
/// stays as it was. Call once, after EndAction of the failed action and before any
/// Isolate. It also marks the detection: the nodes added after it (the diagnostic look)
/// are evidence, not candidates (ModelBelief::probability), in every mode. A model
/// without detection_checks only marks; throws std::invalid_argument for a check not in
/// the list, std::logic_error while an action is open (the state is unchanged then).
///
/// `object`: the object the check names (the monitor's `seen` and `still` watch every object
/// in view, not only the action's), or kNoObject. When its Vision model is not related to the
/// failed action, the detection relates it: a node for that action is appended to it with no
/// ticks (evidence 1), and the check's factor and the candidacy follow as for the others.
/// Throws std::length_error (the state unchanged) when that node would exceed max_nodes.
void ObserveDetection(const IsolatorModel& model, std::string_view check, IsolatorState* state,
                      int object = kNoObject);

/// What the upper level concluded about one node.
struct NodeBelief {
  int action_index = -1;
  double p_failure = 0.0;  ///< P(z_n = F | evidence)
  bool labelled_failure = false;  ///< Viterbi label
};

/// One model's belief after labelUpperLevelLatents.
struct ModelBelief {
  int instance = -1;
  std::string name;
  FailureType type = FailureType::kVision;
  int object = kNoObject;
  /// The model's belief that it failed at some related action up to the detected failure
  /// (used for ranking, the threshold and calibration). Exact mode: P(some candidate node
  /// failed | evidence) (UpperChainResult::p_any_failure), and after ObserveDetection
  /// conditioned on the detection's meaning that some model failed: the models' chains are
  /// independent, so P_i / (1 - prod_j (1 - P_j)) over the listed models. Paper mode: the
  /// highest P(z_n = F | evidence) over the candidate nodes, the paper's rule. Nodes after
  /// ObserveDetection (the diagnostic look) enter every node's evidence through the upper
  /// chain but are no candidates: a fault that starts after the detection did not cause it.
  /// Without a detection every node is a candidate.
  double probability = 0.0;
  /// A candidate node is labelled failure (Viterbi) and the threshold is reached: exact mode
  /// by `probability`, paper mode by that node's posterior (isolateModels).
  bool isolated = false;
  int onset_action = -1;      ///< action index of the first failure-labelled candidate node
  double onset_time_s = 0.0;  ///< estimated fault onset (lower-level Viterbi)
  double log_evidence = 0.0;  ///< log of the upper chain's normaliser
  std::vector<NodeBelief> nodes;
};

struct IsolationResult {
  VerticalMode mode = VerticalMode::kExact;
  double threshold = 0.5;
  /// The isolation followed ObserveDetection (a probability map may condition on it).
  bool detected = false;
  /// isolateModels: the isolated models, most probable first (ties: instance order).
  std::vector<ModelBelief> candidates;
  /// Every instance with at least one candidate node, most probable first.
  std::vector<ModelBelief> beliefs;
};

/// labelUpperLevelLatents + isolateModels over all instances, in `mode`. Call
/// after EndAction of the failed action. Does not modify the state.
IsolationResult Isolate(const IsolatorModel& model, const IsolatorState& state, VerticalMode mode);

/// Baseline: a flat two-state HMM per model over all its related ticks, with no
/// action hierarchy: start P(x_1 = F) = prior, per-tick onset and recovery =
/// the per-action rates / flat_ticks_per_action, the same emissions as the exact
/// lower chain (params.emissions, tempered by evidence_weight; an action's own tables
/// under by_action). A model is isolated when its filtered
/// P(x_T = F | y_1..T) reaches the threshold.
IsolationResult IsolateFlat(const IsolatorModel& model, const IsolatorState& state);

/// Baseline: the relation table alone. Every model related to the last ended
/// action is a candidate with probability 1 / (number of related models).
IsolationResult IsolateRelationOnly(const IsolatorModel& model, const IsolatorState& state);

/// P(z_n = F | evidence so far) of `instance`'s latest node n in exact mode: the filtered
/// belief of a live display (the episode video's timeline). While the node's action runs,
/// its evidence is that of the ticks so far, as if the action ended now, so at an action's
/// last tick the value equals the belief EndAction then gives the node (and, on a failed
/// last action, Isolate's P(z_n = F) before ObserveDetection). Without nodes: P(z_0 = F).
/// Allocates nothing; throws std::out_of_range for an instance outside the model.
double RunningFailureProbability(const IsolatorModel& model, const IsolatorState& state, int instance);

/// Posteriors of one instance's upper chain: marginals P(z_n = F | evidence) and
/// Viterbi labels (exposed for tests and debugging).
struct UpperChainResult {
  std::vector<double> p_failure;
  std::vector<int> labels;
  double log_evidence = 0.0;
  /// P(some candidate node failed | evidence) = 1 - P(z_1..z_C = S | evidence), C the nodes up
  /// to the detection (all nodes without one); 0 without candidate nodes.
  double p_any_failure = 0.0;
};
UpperChainResult SolveUpperChain(const IsolatorModel& model, const IsolatorState& state,
                                 int instance, VerticalMode mode);

}  // namespace faultline::isolation
