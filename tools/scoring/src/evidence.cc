#include "faultline/scoring/evidence.h"

#include <algorithm>

#include <fmt/format.h>

#include "feature_replay.h"

namespace faultline::scoring::internal {

std::vector<FaultEvidence> SymbolEvidence(const record::EpisodeRecord& record, const isolation::IsolatorModel& model,
                                          const std::string& where) {
  std::vector<FaultEvidence> out;
  std::vector<const record::FaultTruth*> faults;
  for (const record::FaultTruth& f : record.faults) {
    if (!f.manifested) continue;
    out.push_back({record::FaultModelName(f.type, f.target), f.type});
    faults.push_back(&f);
  }
  if (out.empty() || !record.detection) return out;
  const double detection_s = record.detection->time_s;
  for (std::size_t k = 0; k < out.size(); ++k) out[k].cause = faults[k]->started && faults[k]->start_s <= detection_s;
  ReplayHooks hooks;
  hooks.tick = [&](const ReplayStep& step, std::size_t t, const isolation::IsolatorState&) {
    const int action = model.action_id(step.action.substr(0, step.action.find('(')));
    const double time_s = step.features->times_s[t];
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (time_s < faults[k]->start_s) continue;
      const auto symbols = step.features->models.find(out[k].model);
      if (symbols == step.features->models.end()) continue;  // not related to this step
      const auto type = isolation::ParseFailureType(out[k].type);
      if (!type) continue;
      const isolation::IsolatorModel::Tables& tables = model.tables(*type);
      const isolation::IsolatorModel::Emissions& em = tables.emissions[static_cast<std::size_t>(action)];
      const std::string& s = symbols->second;
      const int y = s[t] - '0';
      const bool first = t == 0;
      int run = 0;  // of the previous symbol, within the step
      while (!first && run < static_cast<int>(t) && s[t - 1 - static_cast<std::size_t>(run)] == s[t - 1]) ++run;
      const std::size_t at = first ? static_cast<std::size_t>(y) : tables.NextIndex(s[t - 1] - '0', run, y);
      const double log_f = first ? em.log_first_f[at] : em.log_next_f[at];
      const double log_s = first ? em.log_first_s[at] : em.log_next_s[at];
      if (!(log_f > log_s)) continue;
      out[k].by_end = true;
      if (time_s <= detection_s) out[k].by_detection = true;
    }
  };
  ReplayFeatures(record, model, where, hooks);
  return out;
}

EvidenceScore ScoreEvidence(const std::vector<record::EpisodeRecord>& records, const std::vector<std::string>& origins,
                            const std::set<int>& detected, const isolation::IsolatorParams& params) {
  EvidenceScore score;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const record::EpisodeRecord& r = records[i];
    if (!r.scored() || !r.detection || detected.count(r.episode) == 0) continue;
    const std::string where = i < origins.size() ? origins[i] : fmt::format("record {}", i);
    const std::vector<FaultEvidence> faults = SymbolEvidence(r, ReplayModel(r, params), where);
    if (faults.empty()) continue;
    std::map<std::string, EvidenceCounts>& by_type = faults.size() == 1 ? score.single : score.multi;
    for (const FaultEvidence& f : faults) {
      EvidenceCounts& c = by_type[f.type];
      ++c.faults;
      c.by_detection += f.by_detection ? 1 : 0;
      c.by_end += f.by_end ? 1 : 0;
    }
    if (faults.size() < 2) continue;
    ++score.multi_episodes;
    const auto all = [&faults](bool FaultEvidence::*field) {
      return std::all_of(faults.begin(), faults.end(), [field](const FaultEvidence& f) { return f.*field; });
    };
    score.multi_every_by_detection += all(&FaultEvidence::by_detection) ? 1 : 0;
    score.multi_every_by_end += all(&FaultEvidence::by_end) ? 1 : 0;
    const auto causes = std::count_if(faults.begin(), faults.end(), [](const FaultEvidence& f) { return f.cause; });
    if (causes < 2) continue;
    ++score.multi_cause_episodes;
    const bool every_cause_seen =
        std::all_of(faults.begin(), faults.end(), [](const FaultEvidence& f) { return !f.cause || f.by_end; });
    score.multi_every_cause_by_end += every_cause_seen ? 1 : 0;
  }
  return score;
}

}  // namespace faultline::scoring::internal
