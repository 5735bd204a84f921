#include "faultline/scoring/calibration_records.h"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "faultline/common/input_error.h"
#include "faultline/isolation/trace.h"
#include "faultline/scoring/reisolation.h"

namespace faultline::scoring {
namespace {

struct ActiveWindow {
  isolation::FailureType type;
  std::string target;  // object name, or "robot"
  double start_s = 0.0;
  double end_s = 0.0;  // infinity when persistent
};

std::vector<ActiveWindow> Windows(const record::EpisodeRecord& record) {
  std::vector<ActiveWindow> out;
  for (const record::FaultTruth& f : record.faults) {
    if (!f.started) continue;
    const auto type = isolation::ParseFailureType(f.type);
    if (!type) continue;
    out.push_back({*type, f.target, f.start_s,
                   f.persistent ? std::numeric_limits<double>::infinity() : f.start_s + f.duration_s});
  }
  return out;
}

// A fault of `type` on `target` (any target for robot-level models) is active at t.
bool ActiveAt(const std::vector<ActiveWindow>& windows, isolation::FailureType type, const std::string& target,
              double t) {
  for (const ActiveWindow& w : windows) {
    const bool matches = w.type == type && (!isolation::IsPerObject(type) || w.target == target);
    if (matches && t >= w.start_s && t < w.end_s) return true;
  }
  return false;
}

// "Vision(red_box)" -> (kVision, "red_box"); robot-level models -> (type, "robot").
std::optional<std::pair<isolation::FailureType, std::string>> ParseModelName(const std::string& name) {
  for (isolation::FailureType t : isolation::kAllFailureTypes) {
    const std::string label(isolation::FailureTypeLabel(t));
    if (name.rfind(label, 0) != 0) continue;
    if (!isolation::IsPerObject(t)) return std::make_pair(t, std::string("robot"));
    if (name.size() > label.size() + 2 && name[label.size()] == '(' && name.back() == ')') {
      return std::make_pair(t, name.substr(label.size() + 1, name.size() - label.size() - 2));
    }
  }
  return std::nullopt;
}

// The name of plan step `index` ("pick-up" of "pick-up(red_box)"), or the diagnostic
// look's ("observe") for the step after the plan.
std::string ActionName(const record::EpisodeRecord& record, int index, const std::string& where) {
  if (index == static_cast<int>(record.actions.size())) return isolation::kObserveAction;
  if (index < 0 || index > static_cast<int>(record.actions.size())) {
    throw InputError(fmt::format("{}: features of step {}, but the plan has {} actions", where, index,
                                 record.actions.size()));
  }
  const std::string& text = record.actions[static_cast<std::size_t>(index)].action;
  return text.substr(0, text.find('('));
}

}  // namespace

void CountEpisode(const record::EpisodeRecord& record, const std::string& where,
                  isolation::CalibrationCounts* counts) {
  record::RequireCurrentFeatures(record, where);
  const std::vector<ActiveWindow> windows = Windows(record);
  struct Chain {
    isolation::FailureType type;
    std::vector<int> node_latents;
    std::vector<std::string> node_actions;  // the relation table's name of each node's action
  };
  std::map<std::string, Chain> chains;  // per model instance, its related actions in order
  const std::string named = record.detection ? record.detection->object : std::string();
  const std::string vision = named.empty() ? std::string() : record::FaultModelName("vision", named);
  for (const record::ActionFeatures& action : record.features) {
    const std::vector<double>& times = action.times_s;
    const std::string action_name = ActionName(record, action.action_index, where);
    for (const auto& [name, symbols] : action.models) {
      const auto parsed = ParseModelName(name);
      if (!parsed) throw InputError(fmt::format("{}: unknown model '{}' in features", where, name));
      // Named variables, not a structured binding: the lambda below captures them, which
      // clang 14 refuses for bindings (P1091 came with clang 16).
      const isolation::FailureType type = parsed->first;
      const std::string& target = parsed->second;
      const auto active_at = [&](double t) { return ActiveAt(windows, type, target, t); };
      bool node_failed = false;
      bool started_here = false;
      bool seen_success = false;
      int run = 0;  // ticks of the run the previous symbol ends
      for (std::size_t i = 0; i < symbols.size(); ++i) {
        const int y = symbols[i] - '0';
        if (y < 0 || y >= isolation::NumSymbols(type)) {
          throw InputError(fmt::format("{}: model '{}' has symbol '{}' outside its alphabet", where, name, symbols[i]));
        }
        const bool f = active_at(times[i]);
        counts->AddTick(type, f ? 1 : 0, y, /*previous_symbol=*/i == 0 ? -1 : symbols[i - 1] - '0', action_name, run);
        run = i > 0 && symbols[i] == symbols[i - 1] ? run + 1 : 1;
        if (!f) seen_success = true;
        if (f && !node_failed && seen_success) started_here = true;
        node_failed = node_failed || f;
      }
      if (started_here) {
        // Hazard of a fault starting within the action: success ticks, then the onset tick.
        for (std::size_t i = 0; i < symbols.size(); ++i) {
          const bool f = active_at(times[i]);
          counts->AddOnsetTick(type, f);
          if (f) break;
        }
      }
      if (record.detection && action.action_index == record.detection->action_index) {
        counts->AddDetection(type, node_failed ? 1 : 0, record.detection->check, action_name);
      }
      Chain& chain = chains.try_emplace(name, Chain{type, {}, {}}).first->second;
      chain.node_latents.push_back(node_failed ? 1 : 0);
      chain.node_actions.push_back(action_name);
    }
    // The object the detection's check named: the isolator relates its Vision model to the
    // detected action (isolation::ObserveDetection), a node without ticks whose latent is
    // whether the fault was active at the detection.
    if (!named.empty() && action.action_index == record.detection->action_index && !action.models.count(vision)) {
      const int failed = ActiveAt(windows, isolation::FailureType::kVision, named, record.detection->time_s) ? 1 : 0;
      counts->AddDetection(isolation::FailureType::kVision, failed, record.detection->check, action_name);
      Chain& chain = chains.try_emplace(vision, Chain{isolation::FailureType::kVision, {}, {}}).first->second;
      chain.node_latents.push_back(failed);
      chain.node_actions.push_back(action_name);
    }
  }
  for (const auto& [name, chain] : chains) {
    counts->AddFirstNode(chain.type, chain.node_latents.front());
    for (std::size_t n = 1; n < chain.node_latents.size(); ++n) {
      counts->AddNodeTransition(chain.type, chain.node_latents[n - 1], chain.node_latents[n], chain.node_actions[n]);
    }
  }
}

namespace {

bool ConditionedMap(std::string_view isolator) { return isolator != "exact"; }

// The maps of exact, paper and flat fitted on `scored` re-isolated with `params` (identity
// maps first: the base's maps belong to other tables). paper's and flat's are conditioned
// (ProbabilityMap::conditioned): their scores are each model's belief on its own evidence,
// which exact mode conditions on the detection itself. Returns the header's lines.
std::string FitProbabilityMaps(const std::vector<std::pair<record::EpisodeRecord, std::string>>& scored,
                               isolation::IsolatorParams* params) {
  params->probability_maps = {};
  std::map<std::string, std::pair<std::vector<double>, std::vector<int>>> pairs;
  int detected = 0;
  for (const auto& [r, where] : scored) {
    const std::optional<record::Isolation> isolation = Reisolate(r, *params, where);
    if (!isolation) continue;
    ++detected;
    std::set<std::string> causes;
    for (const record::FaultTruth& f : r.faults) {
      if (f.manifested) causes.insert(record::FaultModelName(f.type, f.target));
    }
    for (std::string_view name : isolation::kMappedIsolators) {
      auto& [scores, labels] = pairs[std::string(name)];
      std::vector<double> episode;
      for (const record::Candidate& c : isolation->isolators.at(std::string(name))) {
        episode.push_back(c.probability);
        labels.push_back(causes.count(c.model) ? 1 : 0);
      }
      if (ConditionedMap(name)) episode = isolation::ConditionOnAFailure(episode);
      scores.insert(scores.end(), episode.begin(), episode.end());
    }
  }
  std::string header = fmt::format(
      "Probability maps (Platt): fitted on the {} detected episodes re-isolated with these tables, one pair\n"
      "per candidate (score, whether its model is a manifested fault's):\n",
      detected);
  for (std::string_view name : isolation::kMappedIsolators) {
    const auto& [scores, labels] = pairs[std::string(name)];
    const long causes = std::count(labels.begin(), labels.end(), 1);
    std::optional<isolation::ProbabilityMap> map = isolation::FitProbabilityMap(scores, labels);
    if (map) {
      map->conditioned = ConditionedMap(name);
      *params->probability_maps.Find(name) = *map;
    }
    header += fmt::format("  probability_maps.{}: {} pairs, {} causes{}{}\n", name, scores.size(), causes,
                          map && map->conditioned ? ", the scores conditioned on some model having failed" : "",
                          map ? "" : " (identity: no ranking-keeping map fits)");
  }
  return header;
}

}  // namespace

CalibrationRun CalibrateFromRecords(const std::vector<std::string>& inputs, const isolation::IsolatorParams& base,
                                    double pseudocount, bool by_action) {
  isolation::CalibrationCounts counts;
  CalibrationRun run;
  std::vector<std::pair<record::EpisodeRecord, std::string>> scored;  // with where they came from
  for (const std::string& file : record::RecordInputFiles(inputs)) {
    for (record::EpisodeRecord& r : record::ReadRecordsFile(file)) {
      if (!r.scored()) continue;
      std::string where = fmt::format("{}: episode {}", file, r.episode);
      CountEpisode(r, where, &counts);
      ++run.episodes;
      scored.emplace_back(std::move(r), std::move(where));
    }
  }
  if (run.episodes == 0) throw InputError("no usable episode records in the inputs");
  // The maps' sums in episode order (ties: input order), so they do not depend on the order a
  // campaign's workers finished in (the counts are integers and do not).
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first.episode < b.first.episode; });
  try {
    run.result = isolation::Calibrate(counts, base, pseudocount, /*tie_no_evidence=*/true, by_action);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("calibrate: ") + e.what());
  }
  std::string emissions = "independent emissions";
  if (base.emissions == isolation::EmissionModel::kAutoregressive) {
    emissions = fmt::format("autoregressive emissions, run-length classes from {} ticks", fmt::join(base.run_bins, ", "));
  }
  run.header = fmt::format(
      "Calibrated by `faultline calibrate` from {} episodes (pseudocount {:g};\n{}; the no-evidence symbols\n"
      "unobserved, idle and no_reference tied across latents{}). Samples per estimate:\n",
      run.episodes, pseudocount, emissions,
      by_action ? ";\nper-action tables (emissions, detection, onset) smoothed towards each type's" : "");
  for (const isolation::EstimateSupport& e : run.result.support) run.header += fmt::format("  {}: {:g}\n", e.field, e.samples);
  run.header += FitProbabilityMaps(scored, &run.result.params);
  return run;
}

}  // namespace faultline::scoring
