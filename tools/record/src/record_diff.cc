#include "faultline/record/record_diff.h"

#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "faultline/common/json_diff.h"
#include "faultline/isolation/features.h"

namespace faultline::record {
namespace {

// Action index -> that action's ticks of `model` ("" when the record has none) and times.
struct ModelTicks {
  std::string symbols;
  std::vector<double> times_s;
};
std::map<int, ModelTicks> TicksOf(const EpisodeRecord& record, const std::string& model) {
  std::map<int, ModelTicks> out;
  for (const ActionFeatures& a : record.features) {
    const auto it = a.models.find(model);
    if (it != a.models.end()) out[a.action_index] = ModelTicks{it->second, a.times_s};
  }
  return out;
}

std::string Symbol(isolation::FailureType type, const std::string& symbols, std::size_t tick) {
  if (tick >= symbols.size()) return "absent";
  return std::string(isolation::SymbolName(type, symbols[tick] - '0'));
}

std::string DetectionText(const EpisodeRecord& r) {
  if (!r.detection) return "none";
  return fmt::format("{} by the {} check at {:.2f} s", r.detection->action, r.detection->check, r.detection->time_s);
}

std::string ProbabilityText(const EpisodeRecord& r, const std::string& isolator, const std::string& model) {
  if (!r.isolation) return "no isolation";
  const std::optional<double> p = CandidateProbability(r, isolator, model);
  return p ? fmt::format("{:.3g}", *p) : std::string("not run");
}

}  // namespace

std::optional<std::string> FirstDifference(const EpisodeRecord& stored, const EpisodeRecord& replayed) {
  nlohmann::json a = ToJson(stored);
  nlohmann::json b = ToJson(replayed);
  // What varies with the machine and the pool (EpisodeRecord::wall_time_s, worker, profile).
  for (const char* key : {"wall_time_s", "worker", "profile"}) {
    a.erase(key);
    b.erase(key);
  }
  return common::FirstJsonDifference(a, b, "stored", "replayed");
}

std::set<std::string> FeatureModels(const EpisodeRecord& stored, const EpisodeRecord& replayed) {
  std::set<std::string> models;
  for (const EpisodeRecord* r : {&stored, &replayed}) {
    for (const ActionFeatures& a : r->features) {
      for (const auto& [model, symbols] : a.models) models.insert(model);
    }
  }
  return models;
}

std::optional<double> CandidateProbability(const EpisodeRecord& record, const std::string& isolator,
                                           const std::string& model) {
  if (!record.isolation) return std::nullopt;
  const auto it = record.isolation->isolators.find(isolator);
  if (it == record.isolation->isolators.end()) return std::nullopt;
  for (const Candidate& c : it->second) {
    if (c.model == model) return c.probability;
  }
  return 0.0;
}

std::optional<SymbolDifference> FirstSymbolDifference(const EpisodeRecord& stored, const EpisodeRecord& replayed,
                                                      const std::string& model) {
  const std::optional<isolation::FailureType> known = ModelFailureType(model);
  if (!known) throw std::invalid_argument("unknown model '" + model + "'");
  const isolation::FailureType type = *known;
  const std::map<int, ModelTicks> a = TicksOf(stored, model);
  const std::map<int, ModelTicks> b = TicksOf(replayed, model);
  std::set<int> actions;
  for (const auto& [k, ticks] : a) actions.insert(k);
  for (const auto& [k, ticks] : b) actions.insert(k);
  static const ModelTicks kNone;
  for (int k : actions) {
    const ModelTicks& x = a.count(k) ? a.at(k) : kNone;
    const ModelTicks& y = b.count(k) ? b.at(k) : kNone;
    const std::size_t n = std::max(x.symbols.size(), y.symbols.size());
    for (std::size_t t = 0; t < n; ++t) {
      if (t < x.symbols.size() && t < y.symbols.size() && x.symbols[t] == y.symbols[t]) continue;
      const double time_s = t < x.times_s.size() ? x.times_s[t] : y.times_s.at(t);
      return SymbolDifference{k, static_cast<int>(t), time_s, Symbol(type, x.symbols, t), Symbol(type, y.symbols, t)};
    }
  }
  return std::nullopt;
}

std::string CounterfactualComparison(const EpisodeRecord& stored, const EpisodeRecord& replayed,
                                     const std::vector<FaultTruth>& removed) {
  std::string out;
  for (const FaultTruth& f : removed) {
    out += fmt::format("without {}({}) {}: onset action {} + {:.2f} s, {}, {}\n", f.type, f.target, f.mode,
                       f.onset_action, f.onset_time_s, f.started ? fmt::format("started at {:.2f} s", f.start_s)
                                                                 : std::string("never started"),
                       f.manifested ? "manifested" : "not manifested");
  }
  out += fmt::format("status: stored {}, without {}\n", stored.status, replayed.status);
  out += fmt::format("detection: stored {}; without: {}\n", DetectionText(stored), DetectionText(replayed));
  for (const std::string& model : FeatureModels(stored, replayed)) {
    const std::optional<SymbolDifference> d = FirstSymbolDifference(stored, replayed, model);
    if (!d) {
      out += fmt::format("symbols {}: same\n", model);
      continue;
    }
    out += fmt::format("symbols {}: first differ at action {} tick {} ({:.2f} s): stored {}, without {}\n", model,
                       d->action_index, d->tick, d->time_s, d->stored, d->replayed);
  }
  std::set<std::string> isolators;
  for (const EpisodeRecord* r : {&stored, &replayed}) {
    if (!r->isolation) continue;
    for (const auto& [name, ranked] : r->isolation->isolators) isolators.insert(name);
  }
  for (const FaultTruth& f : removed) {
    const std::string model = FaultModelName(f.type, f.target);
    for (const std::string& isolator : isolators) {
      out += fmt::format("{} {}: stored {}, without {}\n", isolator, model, ProbabilityText(stored, isolator, model),
                         ProbabilityText(replayed, isolator, model));
    }
    if (isolators.empty()) out += fmt::format("{}: no isolation in either record\n", model);
  }
  return out;
}

}  // namespace faultline::record
