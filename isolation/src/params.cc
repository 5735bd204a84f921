#include "faultline/isolation/params.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace faultline::isolation {
namespace {

[[noreturn]] void Reject(const std::string& field, const std::string& message) {
  throw std::invalid_argument(field + ": " + message);
}

void CheckProbability(const std::string& field, double p) {
  if (!std::isfinite(p) || p < 0.0 || p > 1.0) {
    std::ostringstream msg;
    msg << p << " is not a probability in [0, 1]";
    Reject(field, msg.str());
  }
}

void CheckCpt(const std::string& field, const std::vector<double>& cpt, FailureType type) {
  if (static_cast<int>(cpt.size()) != NumSymbols(type)) {
    Reject(field, "has " + std::to_string(cpt.size()) + " entries, the " +
                      std::string(FailureTypeKey(type)) + " alphabet has " +
                      std::to_string(NumSymbols(type)));
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < cpt.size(); ++k) {
    CheckProbability(field + "." + std::string(SymbolName(type, static_cast<int>(k))), cpt[k]);
    sum += cpt[k];
  }
  if (std::abs(sum - 1.0) > kProbabilitySumTolerance) {
    std::ostringstream msg;
    msg.precision(12);
    msg << "sums to " << sum << ", not 1";
    Reject(field, msg.str());
  }
}

// A check table: one probability per detection check (none without checks), summing to 1.
void CheckCheckTable(const std::string& where, const std::vector<double>& table,
                     const std::vector<std::string>& checks) {
  if (table.size() != checks.size()) {
    Reject(where, "has " + std::to_string(table.size()) + " entries for " + std::to_string(checks.size()) +
                      " detection_checks");
  }
  double sum = 0.0;
  for (std::size_t c = 0; c < table.size(); ++c) {
    CheckProbability(where + "." + checks[c], table[c]);
    sum += table[c];
  }
  if (!table.empty() && std::abs(sum - 1.0) > kProbabilitySumTolerance) {
    std::ostringstream msg;
    msg.precision(12);
    msg << "sums to " << sum << ", not 1";
    Reject(where, msg.str());
  }
}

void CheckEvidenceWeight(const std::string& field, double w) {
  if (!std::isfinite(w) || w <= 0.0 || w > 1.0) {
    std::ostringstream msg;
    msg << w << " is not in (0, 1]";
    Reject(field, msg.str());
  }
}

// A next-symbol table of one type: one row per run class and previous symbol.
void CheckNextTable(const std::string& field, const std::vector<std::vector<double>>& table, FailureType t,
                    const std::vector<int>& run_bins) {
  const std::size_t k = static_cast<std::size_t>(NumSymbols(t));
  if (table.size() != run_bins.size() * k) {
    Reject(field, "has " + std::to_string(table.size()) + " rows, autoregressive emissions need one per " +
                      std::string(FailureTypeKey(t)) + " symbol (" + std::to_string(k) + ") and run class (" +
                      std::to_string(run_bins.size()) + ")");
  }
  for (std::size_t row = 0; row < table.size(); ++row) {
    std::string where = field;  // appended in steps: g++ 12 warns falsely (-Wrestrict) on one expression
    where += '.';
    where += SymbolName(t, static_cast<int>(row % k));
    if (run_bins.size() > 1) {
      where += '.';
      where += std::to_string(run_bins[row / k]);
    }
    CheckCpt(where, table[row], t);
  }
}

}  // namespace

void ValidateRunBins(const std::vector<int>& run_bins) {
  if (run_bins.empty() || run_bins.front() != 1) Reject("run_bins", "must start at 1");
  for (std::size_t r = 1; r < run_bins.size(); ++r) {
    if (run_bins[r] <= run_bins[r - 1]) Reject("run_bins", "must be strictly increasing");
  }
  if (run_bins.back() > kMaxRunClassEdge) Reject("run_bins", "must stay within " + std::to_string(kMaxRunClassEdge) + " ticks");
}

int RunClass(const std::vector<int>& run_bins, int run_length) noexcept {
  const auto it = std::upper_bound(run_bins.begin(), run_bins.end(), run_length);
  return it == run_bins.begin() ? 0 : static_cast<int>(it - run_bins.begin()) - 1;
}

const ProbabilityMap* ProbabilityMaps::Find(std::string_view name) const {
  if (name == "exact") return &exact;
  if (name == "paper") return &paper;
  if (name == "flat") return &flat;
  return nullptr;
}

double ProbabilityMapLogit(double p) {
  const double q = std::clamp(p, 0.0, 1.0);
  return std::clamp(std::log(q) - std::log1p(-q), -kMapLogitLimit, kMapLogitLimit);
}

double ApplyProbabilityMap(const ProbabilityMap& map, double p) {
  if (map.slope == 1.0 && map.intercept == 0.0) return p;
  const double z = map.slope * ProbabilityMapLogit(p) + map.intercept;
  return z >= 0.0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
}

std::vector<double> ConditionOnAFailure(std::span<const double> scores) {
  double none = 1.0;
  for (double p : scores) none *= 1.0 - p;
  const double some = 1.0 - none;
  std::vector<double> out(scores.begin(), scores.end());
  if (!(some > 0.0)) return out;  // no model can have failed: nothing to condition on
  for (double& p : out) p = std::min(1.0, p / some);
  return out;
}

std::vector<double> CalibratedProbabilities(const ProbabilityMap& map, std::span<const double> scores,
                                            bool detected) {
  std::vector<double> out =
      map.conditioned && detected ? ConditionOnAFailure(scores) : std::vector<double>(scores.begin(), scores.end());
  for (double& p : out) p = ApplyProbabilityMap(map, p);
  return out;
}

std::string_view VerticalModeKey(VerticalMode mode) {
  return mode == VerticalMode::kPaper ? "paper" : "exact";
}

std::string_view EmissionModelKey(EmissionModel model) {
  return model == EmissionModel::kAutoregressive ? "autoregressive" : "independent";
}

void ValidateParams(const IsolatorParams& params) {
  if (params.version != kParamsVersion) {
    Reject("version", std::to_string(params.version) + " is not a supported version (" +
                          std::to_string(kParamsVersion) + ")");
  }
  if (!std::isfinite(params.threshold) || params.threshold <= 0.0 || params.threshold > 1.0) {
    Reject("threshold", "must be in (0, 1]");
  }
  if (!std::isfinite(params.flat_ticks_per_action) || params.flat_ticks_per_action < 1.0) {
    Reject("baselines.flat_ticks_per_action", "must be at least 1");
  }
  for (std::string_view name : kMappedIsolators) {
    const ProbabilityMap& map = *params.probability_maps.Find(name);
    const std::string field = "probability_maps." + std::string(name);
    if (!std::isfinite(map.slope) || map.slope <= 0.0) Reject(field + ".slope", "must be positive and finite");
    if (!std::isfinite(map.intercept)) Reject(field + ".intercept", "must be finite");
  }
  const FeatureParams& f = params.features;
  if (!(f.position_tolerance_m > 0.0) || !std::isfinite(f.position_tolerance_m)) {
    Reject("features.position_tolerance_m", "must be a positive distance");
  }
  if (!(f.shift_agreement_m > 0.0) || !std::isfinite(f.shift_agreement_m)) {
    Reject("features.shift_agreement_m", "must be a positive distance");
  }
  if (!(f.min_grip_fraction > 0.0 && f.min_grip_fraction <= 1.0)) {
    Reject("features.min_grip_fraction", "must be in (0, 1]");
  }
  if (!(f.min_grip_force_N >= 0.0) || !std::isfinite(f.min_grip_force_N)) {
    Reject("features.min_grip_force_N", "must be a non-negative force");
  }
  if (!(f.closed_gap_m >= 0.0) || !std::isfinite(f.closed_gap_m)) {
    Reject("features.closed_gap_m", "must be a non-negative distance");
  }
  if (!(f.finger_hold_tolerance_m > 0.0) || !std::isfinite(f.finger_hold_tolerance_m)) {
    Reject("features.finger_hold_tolerance_m", "must be a positive distance");
  }
  if (!(f.drop_radius_m > 0.0) || !std::isfinite(f.drop_radius_m)) {
    Reject("features.drop_radius_m", "must be a positive distance");
  }
  for (const auto& [action, related] : params.relations) {
    if (action.empty()) Reject("relations", "an action name is empty");
    for (std::size_t i = 0; i < related.size(); ++i) {
      const Relation& r = related[i];
      const std::string field = "relations." + action + "[" + std::to_string(i) + "]";
      if (IsPerObject(r.type) && r.argument < 0) {
        Reject(field, std::string(FailureTypeKey(r.type)) + " needs an object argument");
      }
      if (!IsPerObject(r.type) && r.argument >= 0) {
        Reject(field, std::string(FailureTypeKey(r.type)) + " takes no argument");
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (related[j].type == r.type && related[j].argument == r.argument) {
          Reject(field, "is listed twice");
        }
      }
    }
  }
  ValidateRunBins(params.run_bins);
  const bool autoregressive = params.emissions == EmissionModel::kAutoregressive;
  if (!autoregressive && params.run_bins.size() > 1) Reject("run_bins", "are given, but the emissions are independent");
  for (std::size_t c = 0; c < params.detection_checks.size(); ++c) {
    const std::string& check = params.detection_checks[c];
    if (check.empty()) Reject("detection_checks", "a check name is empty");
    for (std::size_t d = 0; d < c; ++d) {
      if (params.detection_checks[d] == check) Reject("detection_checks", "'" + check + "' is listed twice");
    }
  }
  for (FailureType t : kAllFailureTypes) {
    const FailureModelParams& m = params.models[static_cast<std::size_t>(t)];
    const std::string field = "models." + std::string(FailureTypeKey(t));
    CheckCheckTable(field + ".detection.success", m.check_success, params.detection_checks);
    CheckCheckTable(field + ".detection.failure", m.check_failure, params.detection_checks);
    CheckProbability(field + ".prior", m.prior_failure);
    CheckProbability(field + ".onset", m.onset);
    CheckProbability(field + ".recovery", m.recovery);
    CheckProbability(field + ".tick_onset", m.tick_onset);
    if (m.tick_onset <= 0.0) {
      Reject(field + ".tick_onset", "must be > 0: a fault must be able to start within an action");
    }
    CheckEvidenceWeight(field + ".evidence_weight", m.evidence_weight);
    CheckCpt(field + ".cpt.success", m.cpt_success, t);
    CheckCpt(field + ".cpt.failure", m.cpt_failure, t);
    // Next-symbol tables: required under autoregressive emissions, refused under independent ones.
    const auto check_next = [&](const std::string& where, const std::vector<std::vector<double>>& s_table,
                                const std::vector<std::vector<double>>& f_table) {
      for (const auto& [name, table] : {std::pair{"success", &s_table}, std::pair{"failure", &f_table}}) {
        const std::string next = where + ".next." + name;
        if (autoregressive) {
          CheckNextTable(next, *table, t, params.run_bins);
        } else if (!table->empty()) {
          Reject(next, "is given, but the emissions are independent");
        }
      }
    };
    for (const auto& [action, e] : m.by_action) {
      const std::string where = field + ".by_action." + action;
      const auto rel = params.relations.find(action);
      const bool related = rel != params.relations.end() &&
                           std::any_of(rel->second.begin(), rel->second.end(), [t](const Relation& r) { return r.type == t; });
      if (!related) Reject(where, "the relation table does not relate " + std::string(FailureTypeKey(t)) + " to '" + action + "'");
      CheckEvidenceWeight(where + ".evidence_weight", e.evidence_weight);
      CheckCpt(where + ".cpt.success", e.cpt_success, t);
      CheckCpt(where + ".cpt.failure", e.cpt_failure, t);
      check_next(where, e.next_success, e.next_failure);
      if (e.onset) CheckProbability(where + ".onset", *e.onset);
      if (e.check_success.empty() && e.check_failure.empty()) continue;
      CheckCheckTable(where + ".detection.success", e.check_success, params.detection_checks);
      CheckCheckTable(where + ".detection.failure", e.check_failure, params.detection_checks);
    }
    check_next(field, m.next_success, m.next_failure);
  }
}

}  // namespace faultline::isolation
