#include "faultline/isolation/isolator.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace faultline::isolation {
namespace {

using Pair = std::array<std::array<double, 2>, 2>;

std::vector<double> LogVector(const std::vector<double>& p) {
  std::vector<double> out(p.size());
  std::transform(p.begin(), p.end(), out.begin(), SafeLog);
  return out;
}

// w * log p elementwise; w > 0 keeps log(0) = kLogZero.
std::vector<double> Tempered(const std::vector<double>& log_p, double w) {
  std::vector<double> out(log_p.size());
  std::transform(log_p.begin(), log_p.end(), out.begin(), [w](double l) { return w * l; });
  return out;
}

std::string InstanceName(FailureType type, const std::string& object) {
  std::string name(FailureTypeLabel(type));
  if (IsPerObject(type)) return name + "(" + object + ")";
  if (type == FailureType::kExternal) return name;
  return name + "(Robot)";
}

// The nodes that can be a cause: those up to the detection (all of them without one).
std::size_t CandidateNodes(const InstanceState& s) {
  return s.nodes_at_detection < 0 ? s.nodes.size() : static_cast<std::size_t>(s.nodes_at_detection);
}

}  // namespace

IsolatorModel::IsolatorModel(IsolatorParams params, std::vector<std::string> object_names,
                             int max_nodes)
    : params_(std::move(params)), object_names_(std::move(object_names)), max_nodes_(max_nodes) {
  ValidateParams(params_);
  if (max_nodes_ < 1) throw std::invalid_argument("max_nodes must be at least 1");
  for (const auto& entry : params_.relations) action_names_.push_back(entry.first);
  std::set<std::string> seen;
  for (const std::string& name : object_names_) {
    if (name.empty()) throw std::invalid_argument("objects: an object name is empty");
    if (!seen.insert(name).second) {
      throw std::invalid_argument("objects: '" + name + "' is listed twice");
    }
  }
  // Fixed instance order: Vision(o) in object order, then the robot/world models.
  for (int o = 0; o < static_cast<int>(object_names_.size()); ++o) {
    instances_.push_back({FailureType::kVision, o,
                          InstanceName(FailureType::kVision, object_names_[static_cast<std::size_t>(o)])});
  }
  for (FailureType t : {FailureType::kGripper, FailureType::kLocalization, FailureType::kExternal}) {
    instances_.push_back({t, kNoObject, InstanceName(t, "")});
  }
  for (FailureType t : kAllFailureTypes) {
    const FailureModelParams& m = params_.models[static_cast<std::size_t>(t)];
    Tables& tab = tables_[static_cast<std::size_t>(t)];
    tab.log_cpt_s = LogVector(m.cpt_success);
    tab.log_cpt_f = LogVector(m.cpt_failure);
    tab.num_symbols = NumSymbols(t);
    for (int d = 0; d <= kMaxRunClassEdge; ++d) tab.run_class.push_back(RunClass(params_.run_bins, std::max(d, 1)));
    const bool autoregressive = params_.emissions == EmissionModel::kAutoregressive;
    auto emissions = [&](const std::vector<double>& cpt_s, const std::vector<double>& cpt_f,
                         const std::vector<std::vector<double>>& next_s, const std::vector<std::vector<double>>& next_f,
                         double w, const std::vector<double>& check_s, const std::vector<double>& check_f) {
      const std::vector<double> log_s = LogVector(cpt_s);
      const std::vector<double> log_f = LogVector(cpt_f);
      Emissions e{Tempered(log_s, w), Tempered(log_f, w), {}, {}, LogVector(check_s), LogVector(check_f)};
      // One row per (run class, previous symbol); independent emissions: one class, every
      // row the CPT itself.
      const std::size_t rows = params_.run_bins.size() * static_cast<std::size_t>(tab.num_symbols);
      for (std::size_t row = 0; row < rows; ++row) {
        const std::vector<double> ts = Tempered(autoregressive ? LogVector(next_s[row]) : log_s, w);
        const std::vector<double> tf = Tempered(autoregressive ? LogVector(next_f[row]) : log_f, w);
        e.log_next_s.insert(e.log_next_s.end(), ts.begin(), ts.end());
        e.log_next_f.insert(e.log_next_f.end(), tf.begin(), tf.end());
      }
      return e;
    };
    const Emissions pooled = emissions(m.cpt_success, m.cpt_failure, m.next_success, m.next_failure,
                                       m.evidence_weight, m.check_success, m.check_failure);
    const auto upper = [&m](double onset) -> Pair {
      return {{{SafeLog(1.0 - onset), SafeLog(onset)}, {SafeLog(m.recovery), SafeLog(1.0 - m.recovery)}}};
    };
    tab.log_a_type = upper(m.onset);
    for (const std::string& action : action_names_) {
      const auto own = m.by_action.find(action);
      const bool own_onset = own != m.by_action.end() && own->second.onset.has_value();
      tab.log_a.push_back(upper(own_onset ? *own->second.onset : m.onset));
      if (own == m.by_action.end()) {
        tab.emissions.push_back(pooled);
        continue;
      }
      const ActionEmissions& a = own->second;
      const bool own_checks = !a.check_success.empty();
      tab.emissions.push_back(emissions(a.cpt_success, a.cpt_failure, a.next_success, a.next_failure,
                                        a.evidence_weight, own_checks ? a.check_success : m.check_success,
                                        own_checks ? a.check_failure : m.check_failure));
    }
    tab.tick_onset = m.tick_onset;
    tab.log_stay = SafeLog(1.0 - m.tick_onset);
    tab.log_start = SafeLog(m.tick_onset);
    const std::array<double, 2> first{SafeLog(1.0 - m.prior_failure), SafeLog(m.prior_failure)};
    tab.log_first = {{first, first}};
    tab.log_flat_start = first;
    const double flat_onset = m.onset / params_.flat_ticks_per_action;
    const double flat_recovery = m.recovery / params_.flat_ticks_per_action;
    tab.log_flat = {{{SafeLog(1.0 - flat_onset), SafeLog(flat_onset)},
                     {SafeLog(flat_recovery), SafeLog(1.0 - flat_recovery)}}};
  }
}

int IsolatorModel::action_id(std::string_view action) const {
  const auto it = std::find(action_names_.begin(), action_names_.end(), action);
  return it == action_names_.end() ? -1 : static_cast<int>(it - action_names_.begin());
}

int IsolatorModel::ObjectIndex(std::string_view name) const {
  for (std::size_t i = 0; i < object_names_.size(); ++i) {
    if (object_names_[i] == name) return static_cast<int>(i);
  }
  return kNoObject;
}

int IsolatorModel::InstanceIndex(FailureType type, int object) const {
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    const ModelInstance& inst = instances_[i];
    if (inst.type == type && (!IsPerObject(type) || inst.object == object)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void IsolatorModel::RelatedInstances(const std::string& action, std::span<const int> args,
                                     std::vector<int>* out) const {
  const auto it = params_.relations.find(action);
  if (it == params_.relations.end()) {
    throw std::invalid_argument("action '" + action + "' is not in the relation table");
  }
  // An instance related twice by one action (stack(o, o)) still gets one node.
  auto add = [out](int instance) {
    if (std::find(out->begin(), out->end(), instance) == out->end()) out->push_back(instance);
  };
  for (const Relation& r : it->second) {
    if (!IsPerObject(r.type)) {
      add(InstanceIndex(r.type));
      continue;
    }
    if (r.argument >= static_cast<int>(args.size())) {
      throw std::invalid_argument("action '" + action + "' relates " +
                                  std::string(FailureTypeKey(r.type)) + " to argument " +
                                  std::to_string(r.argument + 1) + ", but has only " +
                                  std::to_string(args.size()) + " arguments");
    }
    const int object = args[static_cast<std::size_t>(r.argument)];
    if (object < 0 || object >= static_cast<int>(object_names_.size())) {
      throw std::invalid_argument("action '" + action + "' argument " +
                                  std::to_string(r.argument + 1) + " is not a known object");
    }
    add(InstanceIndex(r.type, object));
  }
}

IsolatorState::IsolatorState(const IsolatorModel& model)
    : instances_(static_cast<std::size_t>(model.num_instances())) {
  for (InstanceState& s : instances_) s.nodes.reserve(static_cast<std::size_t>(model.max_nodes()));
  active_.reserve(instances_.size());
  last_related_.reserve(instances_.size());
}

void IsolatorState::Reset() {
  for (InstanceState& s : instances_) {
    s.nodes.clear();
    s.log_q0 = {0.0, kLogZero};
    s.carried = false;
    s.open = false;
    s.flat_ticks = 0;
    s.nodes_at_detection = -1;
  }
  active_.clear();
  last_related_.clear();
  action_id_ = last_action_id_ = -1;
  action_index_ = last_action_index_ = -1;
  in_action_ = false;
  num_plans_ = 0;
}

namespace {

// Exact-mode evidence e(z_prev, z) of the open node from its lower-level accumulators
// after `T` ticks: the vertical transition as if the action ended now.
Pair OpenNodeExactEvidence(const IsolatorModel::Tables& tab, const InstanceState& s, int T) {
  if (T == 0) return {{{0.0, 0.0}, {0.0, 0.0}}};  // no observation: evidence 1 everywhere
  // P(x_T = F) of the fresh child = 1 - (1 - h)^T, computed stably.
  const double log_p_end_f = std::log(-std::expm1(static_cast<double>(T) * std::log1p(-tab.tick_onset)));
  Pair e;
  e[kSuccess][kSuccess] = s.sum_log_s;
  e[kFailure][kSuccess] = s.sum_log_s;
  e[kSuccess][kFailure] = s.fwd_f - log_p_end_f;
  e[kFailure][kFailure] = s.sum_log_f;
  return e;
}

// Filtered belief over the last node's latent value, normalised, in log space; an open
// last node counts with its evidence so far.
std::array<double, 2> FilteredLastBelief(const IsolatorModel& model, const InstanceState& s,
                                         FailureType type) {
  const IsolatorModel::Tables& tab = model.tables(type);
  std::array<double, 2> alpha = s.log_q0;
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    const Pair& trans = (n == 0 && !s.carried) ? tab.log_first : tab.log_a[static_cast<std::size_t>(s.nodes[n].action_id)];
    const bool open = s.open && n + 1 == s.nodes.size();
    const Pair e = open ? OpenNodeExactEvidence(tab, s, s.nodes[n].num_ticks) : s.nodes[n].log_evidence_exact;
    std::array<double, 2> next{kLogZero, kLogZero};
    for (int z = 0; z < 2; ++z) {
      for (int k = 0; k < 2; ++k) next[z] = LogAdd(next[z], alpha[k] + trans[k][z] + e[k][z]);
    }
    alpha = next;
  }
  const double norm = LogAdd(alpha[0], alpha[1]);
  return {alpha[0] - norm, alpha[1] - norm};
}

}  // namespace

void BeginPlan(const IsolatorModel& model, IsolatorState* state) {
  if (state->in_action_) throw std::logic_error("BeginPlan while an action is open");
  for (std::size_t i = 0; i < state->instances_.size(); ++i) {
    InstanceState& s = state->instances_[i];
    if (model.params().carry_belief && !s.nodes.empty()) {
      s.log_q0 = FilteredLastBelief(model, s, model.instances()[i].type);
      s.carried = true;
    } else if (!model.params().carry_belief || state->num_plans_ == 0) {
      s.log_q0 = {0.0, kLogZero};
      s.carried = false;
    }
    // An instance with no node in the previous plan keeps its z_0 belief.
    s.nodes.clear();
    s.nodes_at_detection = -1;
  }
  ++state->num_plans_;
}

void BeginAction(const IsolatorModel& model, int action_index, const std::string& action,
                 std::span<const int> object_args, double time_s, IsolatorState* state) {
  if (state->in_action_) throw std::logic_error("BeginAction while another action is open");
  if (state->num_plans_ == 0) BeginPlan(model, state);
  state->active_.clear();
  try {
    model.RelatedInstances(action, object_args, &state->active_);
    // Check every capacity before touching any node: a throw leaves the state as it was.
    for (int i : state->active_) {
      if (static_cast<int>(state->instances_[static_cast<std::size_t>(i)].nodes.size()) >=
          model.max_nodes()) {
        throw std::length_error(model.instances()[static_cast<std::size_t>(i)].name +
                                ": plan has more than " + std::to_string(model.max_nodes()) +
                                " related actions (max_nodes)");
      }
    }
  } catch (...) {
    state->active_.clear();
    throw;
  }
  state->action_id_ = model.action_id(action);  // in the table: RelatedInstances checked it
  state->action_index_ = action_index;
  state->action_start_s_ = time_s;
  for (int i : state->active_) {
    InstanceState& s = state->instances_[static_cast<std::size_t>(i)];
    UpperNode node;
    node.action_index = action_index;
    node.action_id = state->action_id_;
    node.start_time_s = time_s;
    node.onset_time_s = time_s;
    s.nodes.push_back(node);  // within reserved capacity: no allocation
    s.open = true;
    s.sum_log_s = s.sum_log_f = 0.0;
    s.fwd_s = s.fwd_f = 0.0;
    s.min_log_s = s.min_log_f = 0.0;
    s.vit_s = s.vit_f = 0.0;
    s.vit_onset_s = time_s;
    s.last_symbol = -1;
    s.run_length = 0;
  }
  state->in_action_ = true;
}

namespace {

// One tick of one active instance: symbol y at time_s.
void StepInstance(const IsolatorModel::Tables& tab, int action_id, int y, double time_s,
                  InstanceState* state) noexcept {
  InstanceState& s = *state;
  const auto sym = static_cast<std::size_t>(y);
  UpperNode& node = s.nodes.back();
  // The action's emission log-factors drive the exact chain and the flat baseline; paper
  // mode's minima take the type's raw CPTs.
  const IsolatorModel::Emissions& em = tab.emissions[static_cast<std::size_t>(action_id)];
  const bool first = node.num_ticks == 0;
  const std::size_t at = first ? sym : tab.NextIndex(s.last_symbol, s.run_length, y);
  const double ls = first ? em.log_first_s[sym] : em.log_next_s[at];
  const double lf = first ? em.log_first_f[sym] : em.log_next_f[at];
  if (first) {
    s.sum_log_s = ls;
    s.sum_log_f = lf;
    s.fwd_s = tab.log_stay + ls;
    s.fwd_f = tab.log_start + lf;
    s.min_log_s = tab.log_cpt_s[sym];
    s.min_log_f = tab.log_cpt_f[sym];
    s.vit_s = tab.log_stay + ls;
    s.vit_f = tab.log_start + lf;
    s.vit_onset_s = time_s;
  } else {
    s.sum_log_s += ls;
    s.sum_log_f += lf;
    // Forward step of the fresh-onset child: F is absorbing.
    s.fwd_f = LogAdd(s.fwd_s + tab.log_start, s.fwd_f) + lf;
    s.fwd_s = s.fwd_s + tab.log_stay + ls;
    s.min_log_s = std::min(s.min_log_s, tab.log_cpt_s[sym]);
    s.min_log_f = std::min(s.min_log_f, tab.log_cpt_f[sym]);
    // Viterbi step: v_t(s) = max_k v_t-1(k) a(k, s) b_s(y_t).
    const double from_s = s.vit_s + tab.log_start;
    if (from_s > s.vit_f) {
      s.vit_f = from_s + lf;
      s.vit_onset_s = time_s;
    } else {
      s.vit_f += lf;
    }
    s.vit_s = s.vit_s + tab.log_stay + ls;
  }
  s.run_length = !first && y == s.last_symbol ? s.run_length + 1 : 1;
  s.last_symbol = y;
  ++node.num_ticks;
  if (s.flat_ticks == 0) {
    s.flat_alpha = {tab.log_flat_start[0] + ls, tab.log_flat_start[1] + lf};
  } else {
    const std::array<double, 2> a = s.flat_alpha;
    s.flat_alpha[0] = LogAdd(a[0] + tab.log_flat[0][0], a[1] + tab.log_flat[1][0]) + ls;
    s.flat_alpha[1] = LogAdd(a[0] + tab.log_flat[0][1], a[1] + tab.log_flat[1][1]) + lf;
  }
  ++s.flat_ticks;
}

}  // namespace

void Update(const IsolatorModel& model, const Observation& obs, const Expectation& expect,
            IsolatorState* state) noexcept {
  if (!state->in_action_) return;
  const FeatureParams& fp = model.params().features;
  for (int i : state->active_) {
    const ModelInstance& inst = model.instances()[static_cast<std::size_t>(i)];
    StepInstance(model.tables(inst.type), state->action_id_, ComputeFeature(inst.type, inst.object, obs, expect, fp),
                 obs.time_s, &state->instances_[static_cast<std::size_t>(i)]);
  }
}

void UpdateSymbols(const IsolatorModel& model, std::span<const int> symbols, double time_s,
                   IsolatorState* state) {
  if (!state->in_action_) throw std::logic_error("UpdateSymbols outside an action");
  if (symbols.size() != state->active_.size()) {
    throw std::invalid_argument("UpdateSymbols: " + std::to_string(symbols.size()) + " symbols for " +
                                std::to_string(state->active_.size()) + " active models");
  }
  for (std::size_t k = 0; k < symbols.size(); ++k) {
    const ModelInstance& inst = model.instances()[static_cast<std::size_t>(state->active_[k])];
    if (symbols[k] < 0 || symbols[k] >= NumSymbols(inst.type)) {
      throw std::invalid_argument("UpdateSymbols: symbol " + std::to_string(symbols[k]) + " is outside the " +
                                  std::string(FailureTypeKey(inst.type)) + " alphabet (" + inst.name + ")");
    }
  }
  for (std::size_t k = 0; k < symbols.size(); ++k) {
    const int i = state->active_[k];
    StepInstance(model.tables(model.instances()[static_cast<std::size_t>(i)].type), state->action_id_, symbols[k],
                 time_s, &state->instances_[static_cast<std::size_t>(i)]);
  }
}

void EndAction(const IsolatorModel& model, double time_s, IsolatorState* state) {
  if (!state->in_action_) throw std::logic_error("EndAction without an open action");
  for (int i : state->active_) {
    const ModelInstance& inst = model.instances()[static_cast<std::size_t>(i)];
    InstanceState& s = state->instances_[static_cast<std::size_t>(i)];
    const IsolatorModel::Tables& tab = model.tables(inst.type);
    UpperNode& node = s.nodes.back();
    node.end_time_s = time_s;
    const int T = node.num_ticks;
    node.log_evidence_exact = OpenNodeExactEvidence(tab, s, T);
    if (T == 0) {
      // No observation during the action: evidence 1 for every configuration.
      node.log_evidence_paper = node.log_evidence_exact;
    } else {
      node.log_evidence_paper = {{{s.min_log_s, s.min_log_f}, {s.min_log_s, s.min_log_f}}};
      node.onset_time_s = s.vit_onset_s;
    }
    s.open = false;
  }
  state->last_related_ = state->active_;  // within reserved capacity
  state->last_action_id_ = state->action_id_;
  state->last_action_index_ = state->action_index_;
  state->last_start_s_ = state->action_start_s_;
  state->last_end_s_ = time_s;
  state->active_.clear();
  state->in_action_ = false;
}

void ObserveDetection(const IsolatorModel& model, std::string_view check, IsolatorState* state, int object) {
  if (state->in_action_) throw std::logic_error("ObserveDetection while an action is open");
  const std::vector<std::string>& checks = model.params().detection_checks;
  const auto it = std::find(checks.begin(), checks.end(), check);
  if (!checks.empty() && it == checks.end()) {
    throw std::invalid_argument("detection check '" + std::string(check) + "' is not in the parameters' detection_checks");
  }
  // The named object's Vision model, related to the failed action by the detection.
  const int named = object == kNoObject || state->last_action_index_ < 0
                        ? -1
                        : model.InstanceIndex(FailureType::kVision, object);
  const std::vector<int>& related = state->last_related_;
  if (named >= 0 && std::find(related.begin(), related.end(), named) == related.end()) {
    InstanceState& s = state->instances_[static_cast<std::size_t>(named)];
    if (static_cast<int>(s.nodes.size()) >= model.max_nodes()) {
      throw std::length_error(model.instances()[static_cast<std::size_t>(named)].name + ": plan has more than " +
                              std::to_string(model.max_nodes()) + " related actions (max_nodes)");
    }
    UpperNode node;
    node.action_index = state->last_action_index_;
    node.action_id = state->last_action_id_;
    node.start_time_s = node.onset_time_s = state->last_start_s_;
    node.end_time_s = state->last_end_s_;
    s.nodes.push_back(node);  // within reserved capacity; no ticks: evidence 1 everywhere
    state->last_related_.push_back(named);
  }
  for (InstanceState& s : state->instances_) {
    if (s.nodes_at_detection < 0) s.nodes_at_detection = static_cast<int>(s.nodes.size());
  }
  if (checks.empty()) return;
  const auto c = static_cast<std::size_t>(it - checks.begin());
  for (int i : state->last_related_) {
    const IsolatorModel::Emissions& em = model.tables(model.instances()[static_cast<std::size_t>(i)].type)
                                             .emissions[static_cast<std::size_t>(state->last_action_id_)];
    InstanceState& s = state->instances_[static_cast<std::size_t>(i)];
    for (auto& row : s.nodes.back().log_evidence_exact) {
      row[kSuccess] += em.log_check_s[c];
      row[kFailure] += em.log_check_f[c];
    }
    if (s.flat_ticks > 0) {
      s.flat_alpha[kSuccess] += em.log_check_s[c];
      s.flat_alpha[kFailure] += em.log_check_f[c];
    }
  }
}

double RunningFailureProbability(const IsolatorModel& model, const IsolatorState& state, int instance) {
  const InstanceState& s = state.instances().at(static_cast<std::size_t>(instance));
  if (s.nodes.empty()) return std::exp(s.log_q0[kFailure]);
  const std::array<double, 2> belief =
      FilteredLastBelief(model, s, model.instances()[static_cast<std::size_t>(instance)].type);
  return std::exp(belief[kFailure]);
}

UpperChainResult SolveUpperChain(const IsolatorModel& model, const IsolatorState& state,
                                 int instance, VerticalMode mode) {
  const InstanceState& s = state.instances()[static_cast<std::size_t>(instance)];
  const IsolatorModel::Tables& tab = model.tables(model.instances()[static_cast<std::size_t>(instance)].type);
  const std::size_t K = s.nodes.size();
  UpperChainResult out;
  if (K == 0) return out;
  // psi_n(k, z) = log T_n(k, z) + log e_n(k, z), with z_0 ~ q0.
  std::vector<Pair> psi(K);
  for (std::size_t n = 0; n < K; ++n) {
    const Pair& into = mode == VerticalMode::kPaper ? tab.log_a_type : tab.log_a[static_cast<std::size_t>(s.nodes[n].action_id)];
    const Pair& trans = (n == 0 && !s.carried) ? tab.log_first : into;
    const Pair& e = mode == VerticalMode::kExact ? s.nodes[n].log_evidence_exact
                                                 : s.nodes[n].log_evidence_paper;
    for (int k = 0; k < 2; ++k) {
      for (int z = 0; z < 2; ++z) psi[n][k][z] = trans[k][z] + e[k][z];
    }
  }
  std::vector<std::array<double, 2>> alpha(K), beta(K);
  for (int z = 0; z < 2; ++z) {
    alpha[0][z] = LogAdd(s.log_q0[0] + psi[0][0][z], s.log_q0[1] + psi[0][1][z]);
  }
  for (std::size_t n = 1; n < K; ++n) {
    for (int z = 0; z < 2; ++z) {
      alpha[n][z] = LogAdd(alpha[n - 1][0] + psi[n][0][z], alpha[n - 1][1] + psi[n][1][z]);
    }
  }
  beta[K - 1] = {0.0, 0.0};
  for (std::size_t n = K - 1; n-- > 0;) {
    for (int k = 0; k < 2; ++k) {
      beta[n][k] = LogAdd(psi[n + 1][k][0] + beta[n + 1][0], psi[n + 1][k][1] + beta[n + 1][1]);
    }
  }
  out.log_evidence = LogAdd(alpha[K - 1][0], alpha[K - 1][1]);
  // P(every candidate node succeeded, evidence): z_1..z_C = S, the later nodes summed out by
  // the backward message of z_C = S.
  const std::size_t C = CandidateNodes(s);
  if (C > 0) {
    double all_success = LogAdd(s.log_q0[0] + psi[0][0][0], s.log_q0[1] + psi[0][1][0]);
    for (std::size_t n = 1; n < C; ++n) all_success += psi[n][0][0];
    out.p_any_failure = -std::expm1(all_success + beta[C - 1][0] - out.log_evidence);
  }
  out.p_failure.resize(K);
  for (std::size_t n = 0; n < K; ++n) {
    const double lf = alpha[n][1] + beta[n][1];
    const double ls = alpha[n][0] + beta[n][0];
    out.p_failure[n] = std::exp(lf - LogAdd(ls, lf));
  }
  // Viterbi over z_1..z_K; z_0 (the belief carried from the previous plan) is
  // summed out, not labelled, so v_1 = alpha_1. Ties keep success.
  std::vector<std::array<double, 2>> v(K);
  std::vector<std::array<int, 2>> back(K);
  v[0] = alpha[0];
  for (std::size_t n = 1; n < K; ++n) {
    for (int z = 0; z < 2; ++z) {
      const double from_s = v[n - 1][0] + psi[n][0][z];
      const double from_f = v[n - 1][1] + psi[n][1][z];
      back[n][z] = from_f > from_s ? kFailure : kSuccess;
      v[n][z] = std::max(from_s, from_f);
    }
  }
  out.labels.resize(K);
  int z = v[K - 1][1] > v[K - 1][0] ? kFailure : kSuccess;
  for (std::size_t n = K; n-- > 0;) {
    out.labels[n] = z;
    if (n > 0) z = back[n][z];
  }
  return out;
}

namespace {

ModelBelief BeliefOf(const IsolatorModel& model, int instance) {
  const ModelInstance& inst = model.instances()[static_cast<std::size_t>(instance)];
  ModelBelief b;
  b.instance = instance;
  b.name = inst.name;
  b.type = inst.type;
  b.object = inst.object;
  return b;
}

// A detected failure means some model failed: conditions the models' independent beliefs
// p_i = P(model i failed | its evidence) on that (isolation::ConditionOnAFailure).
void ConditionOnTheDetection(IsolationResult* result) {
  std::vector<double> p;
  for (const ModelBelief& b : result->beliefs) p.push_back(b.probability);
  p = ConditionOnAFailure(p);
  for (std::size_t k = 0; k < p.size(); ++k) result->beliefs[k].probability = p[k];
}

// Most probable first (stable: ties keep instance order); candidates = isolated.
void RankAndSelect(IsolationResult* result) {
  std::stable_sort(result->beliefs.begin(), result->beliefs.end(),
                   [](const ModelBelief& a, const ModelBelief& b) { return a.probability > b.probability; });
  for (const ModelBelief& b : result->beliefs) {
    if (b.isolated) result->candidates.push_back(b);
  }
}

}  // namespace

IsolationResult Isolate(const IsolatorModel& model, const IsolatorState& state, VerticalMode mode) {
  IsolationResult result;
  result.detected = state.detected();
  result.mode = mode;
  result.threshold = model.params().threshold;
  for (int i = 0; i < model.num_instances(); ++i) {
    const InstanceState& s = state.instances()[static_cast<std::size_t>(i)];
    const std::size_t candidates = CandidateNodes(s);
    if (candidates == 0) continue;
    const UpperChainResult chain = SolveUpperChain(model, state, i, mode);
    ModelBelief b = BeliefOf(model, i);
    b.log_evidence = chain.log_evidence;
    double highest_node = 0.0;          // the paper's rule: its highest node posterior ...
    bool labelled_failure = false;
    bool labelled_above = false;        // ... and a failure-labelled node at the threshold
    for (std::size_t n = 0; n < s.nodes.size(); ++n) {
      const bool failed = chain.labels[n] == kFailure;
      b.nodes.push_back({s.nodes[n].action_index, chain.p_failure[n], failed});
      if (n >= candidates) continue;  // after the detection: evidence only
      highest_node = std::max(highest_node, chain.p_failure[n]);
      if (!failed) continue;
      labelled_failure = true;
      if (b.onset_action < 0) {
        b.onset_action = s.nodes[n].action_index;
        // A fault entering from a success-labelled (or fresh) predecessor started
        // inside this action: the lower Viterbi's onset; else it was already active.
        const bool fresh = n == 0 ? !s.carried || s.log_q0[1] < s.log_q0[0]
                                  : chain.labels[n - 1] == kSuccess;
        b.onset_time_s = fresh ? s.nodes[n].onset_time_s : s.nodes[n].start_time_s;
      }
      if (chain.p_failure[n] >= result.threshold) labelled_above = true;
    }
    // Exact mode: that the model failed at some candidate node (its threshold test follows the
    // conditioning below).
    const bool exact = mode == VerticalMode::kExact;
    b.probability = exact ? chain.p_any_failure : highest_node;
    b.isolated = exact ? labelled_failure : labelled_above;
    result.beliefs.push_back(std::move(b));
  }
  if (mode == VerticalMode::kExact) {
    if (state.detected()) ConditionOnTheDetection(&result);
    for (ModelBelief& b : result.beliefs) b.isolated = b.isolated && b.probability >= result.threshold;
  }
  RankAndSelect(&result);
  return result;
}

IsolationResult IsolateFlat(const IsolatorModel& model, const IsolatorState& state) {
  IsolationResult result;
  result.detected = state.detected();
  result.mode = model.params().mode;
  result.threshold = model.params().threshold;
  for (int i = 0; i < model.num_instances(); ++i) {
    const InstanceState& s = state.instances()[static_cast<std::size_t>(i)];
    if (s.flat_ticks == 0) continue;
    ModelBelief b = BeliefOf(model, i);
    b.log_evidence = LogAdd(s.flat_alpha[0], s.flat_alpha[1]);
    b.probability = std::exp(s.flat_alpha[1] - b.log_evidence);
    b.isolated = b.probability >= result.threshold;
    result.beliefs.push_back(std::move(b));
  }
  RankAndSelect(&result);
  return result;
}

IsolationResult IsolateRelationOnly(const IsolatorModel& model, const IsolatorState& state) {
  IsolationResult result;
  result.detected = state.detected();
  result.mode = model.params().mode;
  result.threshold = 0.0;
  const auto& related = state.last_related();
  for (int i : related) {
    ModelBelief b = BeliefOf(model, i);
    b.probability = 1.0 / static_cast<double>(related.size());
    b.isolated = true;
    result.beliefs.push_back(std::move(b));
  }
  RankAndSelect(&result);
  return result;
}

}  // namespace faultline::isolation
