#include "faultline/campaign/replay.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "faultline/campaign/campaign_runner.h"
#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/common/json_diff.h"
#include "faultline/common/json_reader.h"
#include "faultline/learned/forest.h"
#include "faultline/record/record_diff.h"
#include "faultline/testbed/episode_loop.h"

namespace faultline::campaign {
namespace {

// campaign.json is a few kilobytes; anything near this is not one.
constexpr std::size_t kMaxCampaignJsonBytes = 16u << 20;

}  // namespace

Campaign RecordedCampaign(const std::string& dir, std::string* changed) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir + ": no such campaign folder");
  const std::string path = (fs::path(dir) / "campaign.json").string();
  if (!fs::exists(path)) throw InputError(path + ": missing (not a campaign's output folder?)");
  const common::JsonPlace place{path, 0};
  const nlohmann::json doc = common::ParseJson(common::ReadTextFile(path, kMaxCampaignJsonBytes), place);
  common::JsonObject file(doc, place);
  const std::string source = file.String("source");
  common::JsonObject recorded_campaign = file.Object("campaign");
  const int episodes = recorded_campaign.Int("episodes");
  const nlohmann::json& scenarios = recorded_campaign.Array("scenarios");
  if (scenarios.empty()) recorded_campaign.Fail("scenarios", "expected at least one scenario");
  const std::string control = common::JsonObject(scenarios[0], place, "campaign.scenarios[0]").String("control");
  if (!fs::is_regular_file(source)) {
    throw InputError(fmt::format("{}: the campaign file it records, '{}', is missing (a relative path is resolved from "
                                 "the current directory, as when the campaign ran)",
                                 path, source));
  }
  Campaign campaign = LoadCampaign(source);
  // The command line's overrides (--episodes, --control) are recorded, not in the file.
  campaign.episodes = episodes;
  if (ResolvedJson(campaign)["scenarios"][0]["control"] != control) {
    campaign.control = testbed::ParseControlMode(control);
    if (!campaign.control) recorded_campaign.Fail("scenarios[0].control", "unknown control mode '" + control + "'");
  }
  const nlohmann::json& recorded = doc.at("campaign");
  if (const auto d = common::FirstJsonDifference(recorded, ResolvedJson(campaign), "recorded", "now")) {
    const std::string message = fmt::format("{}: the campaign {} loads from '{}' is not the recorded one (campaign.{})",
                                            path, campaign.name, source, *d);
    if (!changed) throw InputError(message + "; replay needs the files the campaign ran with");
    *changed = message;
  }
  return campaign;
}

namespace {

// The episode's spec without the faults `without` (indices into the stored record's faults,
// the order DeriveEpisode drew them in); their truth goes to `removed`, in index order.
EpisodeSpec SpecWithout(const Campaign& campaign, const std::string& dir, const record::EpisodeRecord& stored,
                        const std::string& stored_where, const std::vector<int>& without_faults,
                        std::vector<record::FaultTruth>* removed) {
  const int episode = stored.episode;
  EpisodeSpec spec = DeriveEpisode(campaign, episode);
  const std::set<int> without(without_faults.begin(), without_faults.end());
  const int faults = static_cast<int>(spec.faults.size());
  for (int k : without_faults) {
    if (k < 0 || k >= faults) {
      throw InputError(fmt::format("{}: episode {} has no fault {} (it has {} fault{}{})", dir, episode, k, faults,
                                   faults == 1 ? "" : "s", faults ? fmt::format(", 0 to {}", faults - 1) : ""));
    }
  }
  if (!without.empty() && stored.faults.size() != spec.faults.size()) {
    throw InputError(fmt::format("{}: episode {} records {} faults, the campaign draws {}", stored_where, episode,
                                 stored.faults.size(), spec.faults.size()));
  }
  if (without.size() != without_faults.size()) {
    throw InputError(fmt::format("{}: episode {}: a fault to take out is named twice", dir, episode));
  }
  for (auto k = without.rbegin(); k != without.rend(); ++k) {
    removed->insert(removed->begin(), stored.faults.at(static_cast<std::size_t>(*k)));
    spec.faults.erase(spec.faults.begin() + *k);
  }
  return spec;
}

// Every record in dir's results files with where it is ("file:line").
std::vector<std::pair<record::EpisodeRecord, std::string>> StoredRecords(const std::string& dir) {
  std::vector<std::pair<record::EpisodeRecord, std::string>> out;
  for (const std::string& file : record::RecordInputFiles({dir})) {
    std::vector<int> lines;
    std::vector<record::EpisodeRecord> records = record::ReadRecordsFile(file, &lines);
    for (std::size_t i = 0; i < records.size(); ++i) {
      out.emplace_back(std::move(records[i]), fmt::format("{}:{}", file, lines[i]));
    }
  }
  return out;
}

bool SameDetection(const record::EpisodeRecord& a, const record::EpisodeRecord& b) {
  if (!a.detection || !b.detection) return !a.detection && !b.detection;
  return a.detection->action_index == b.detection->action_index && a.detection->check == b.detection->check &&
         a.detection->object == b.detection->object && a.detection->time_s == b.detection->time_s;
}

}  // namespace

ReplayOutcome ReplayEpisode(const std::string& dir, int episode, const testbed::EpisodeOptions& options,
                            bool allow_changed_files, const std::vector<int>& without_faults) {
  ReplayOutcome out;
  const Campaign campaign = RecordedCampaign(dir, allow_changed_files ? &out.changed_files : nullptr);
  out.params = campaign.params;
  if (episode < 0 || episode >= campaign.episodes) {
    throw InputError(fmt::format("{}: no episode {} (the campaign has episodes 0 to {})", dir, episode,
                                 campaign.episodes - 1));
  }
  bool found = false;
  for (auto& [r, where] : StoredRecords(dir)) {
    if (r.episode != episode || found) continue;
    out.stored = std::move(r);
    out.stored_where = std::move(where);
    found = true;
  }
  if (!found) throw InputError(fmt::format("{}: episode {} has no record in its results files", dir, episode));
  const EpisodeSpec spec = SpecWithout(campaign, dir, out.stored, out.stored_where, without_faults, &out.removed);
  testbed::EpisodeRunner runner(campaign.params, learned::LoadForestBeside(campaign.params_resolved_path));
  out.replayed = runner.Run(EpisodeScenario(campaign, spec), spec.seed, episode, options);
  out.difference = record::FirstDifference(out.stored, out.replayed);
  return out;
}

std::vector<int> EpisodeCauses(const record::EpisodeRecord& r) {
  std::vector<int> out;
  if (!r.scored() || !r.detection) return out;
  for (std::size_t k = 0; k < r.faults.size(); ++k) {
    const record::FaultTruth& f = r.faults[k];
    if (f.manifested && f.started && f.start_s <= r.detection->time_s) out.push_back(static_cast<int>(k));
  }
  return out;
}

CausesWithout RunCausesWithout(const std::string& dir, const CausesProgress& progress) {
  const Campaign campaign = RecordedCampaign(dir);
  CausesWithout out;
  out.campaign = campaign.name;
  std::vector<std::pair<record::EpisodeRecord, std::string>> stored = StoredRecords(dir);
  std::stable_sort(stored.begin(), stored.end(),
                   [](const auto& a, const auto& b) { return a.first.episode < b.first.episode; });
  int total = 0;
  for (const auto& entry : stored) {
    const std::size_t causes = EpisodeCauses(entry.first).size();
    if (causes >= 2) total += static_cast<int>(causes);
  }
  testbed::EpisodeRunner runner(campaign.params, learned::LoadForestBeside(campaign.params_resolved_path));
  int done = 0;
  for (const auto& entry : stored) {
    const record::EpisodeRecord& stored_record = entry.first;
    const std::string& where = entry.second;
    const std::vector<int> causes = EpisodeCauses(stored_record);
    if (causes.size() < 2) continue;
    ++out.episodes;
    for (int k : causes) {
      if (progress) progress(done, total, stored_record.episode);
      std::vector<record::FaultTruth> removed;
      const EpisodeSpec spec = SpecWithout(campaign, dir, stored_record, where, {k}, &removed);
      const record::EpisodeRecord without =
          runner.Run(EpisodeScenario(campaign, spec), spec.seed, stored_record.episode, {});
      CauseWithout c;
      c.episode = stored_record.episode;
      c.fault = k;
      c.truth = removed.front();
      c.model = record::FaultModelName(c.truth.type, c.truth.target);
      for (int j : causes) {
        if (j != k) c.other_causes.push_back(stored_record.faults[static_cast<std::size_t>(j)]);
      }
      c.probability = record::CandidateProbability(stored_record, "exact", c.model).value_or(0.0);
      c.named = stored_record.isolation && c.probability >= stored_record.isolation->threshold;
      c.probability_without = record::CandidateProbability(without, "exact", c.model);
      c.detection_same = SameDetection(stored_record, without);
      c.own_symbols_same = !record::FirstSymbolDifference(stored_record, without, c.model);
      const std::set<std::string> models = record::FeatureModels(stored_record, without);
      c.all_symbols_same = std::none_of(models.begin(), models.end(), [&](const std::string& model) {
        return record::FirstSymbolDifference(stored_record, without, model).has_value();
      });
      out.causes.push_back(std::move(c));
      ++done;
    }
  }
  if (progress) progress(done, total, -1);
  return out;
}

std::string CausesWithoutReport(const CausesWithout& study, const std::string& dir) {
  std::map<int, std::vector<const CauseWithout*>> by_episode;
  for (const CauseWithout& c : study.causes) by_episode[c.episode].push_back(&c);
  int every_named = 0;
  std::vector<int> own_list, all_list;
  for (const auto& [episode, causes] : by_episode) {
    bool named = true, own = false, all = false;
    for (const CauseWithout* c : causes) {
      named = named && c->named;
      own = own || (c->own_symbols_same && c->detection_same);
      all = all || (c->all_symbols_same && c->detection_same);
    }
    every_named += named ? 1 : 0;
    if (own) own_list.push_back(episode);
    if (all) all_list.push_back(episode);
  }
  const int unseen_own = static_cast<int>(own_list.size());
  const int unseen_all = static_cast<int>(all_list.size());
  const int n = study.episodes;
  const auto share = [n](int k) { return n > 0 ? fmt::format("{:.1f}%", 100.0 * k / n) : std::string("n/a"); };
  const auto join = [](const std::vector<int>& v) {
    std::string s;
    for (int e : v) s += (s.empty() ? "" : ", ") + std::to_string(e);
    return s.empty() ? std::string("none") : s;
  };
  std::string md = fmt::format("# Each cause taken out: campaign {}\n\n", study.campaign);
  md += fmt::format(
      "`faultline counterfactuals {}`. Every detected episode with two or more causes (manifested faults begun at "
      "or before the detection) ran again once without each cause (`faultline replay {} --episode K "
      "--without-fault I`): the same seeds, jitter and other faults. A symbol or a detection that does not change "
      "when a cause is taken out is no evidence of it. When neither its own model's symbols nor the detection "
      "change, an isolator whose models each read only their own symbols and the detection (`paper` mode, the "
      "flat baseline; `exact` also conditions on the other models' beliefs) gives the cause the same "
      "probability as in the episode without it, where naming it is a false alarm; when no model's symbols "
      "change either, no isolator that reads these records can tell the two episodes apart.\n\n",
      dir, dir);
  md += fmt::format("- Episodes with two or more causes: {}; every cause named by `exact` (at or above the threshold): "
                    "{} ({}).\n",
                    n, every_named, share(every_named));
  md += fmt::format("- With a cause that left its own model's symbols and the detection as they were without it: {} "
                    "({}): episodes {}. An isolator of separate models names every cause in at most {} ({}) "
                    "unless it also names causes that did not happen.\n",
                    unseen_own, share(unseen_own), join(own_list), n - unseen_own, share(n - unseen_own));
  md += fmt::format("- With a cause that left every model's symbols and the detection as they were without it: {} "
                    "({}): episodes {}. Any isolator reading the records: at most {} ({}), on the same terms.\n\n",
                    unseen_all, share(unseen_all), join(all_list), n - unseen_all, share(n - unseen_all));
  md += "| episode | fault | cause | mode | other causes | `exact`, named | `exact` P | P without it | its model's "
        "symbols | every model's symbols | detection |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CauseWithout& c : study.causes) {
    std::string others;
    for (const record::FaultTruth& f : c.other_causes) {
      others += fmt::format("{}{} {}", others.empty() ? "" : ", ", record::FaultModelName(f.type, f.target), f.mode);
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {:.3g} | {} | {} | {} | {} |\n", c.episode, c.fault, c.model,
                      c.truth.mode,
                      others, c.named ? "yes" : "no", c.probability,
                      c.probability_without ? fmt::format("{:.3g}", *c.probability_without)
                                            : std::string("no detection"),
                      c.own_symbols_same ? "same" : "changed", c.all_symbols_same ? "same" : "changed",
                      c.detection_same ? "same" : "changed");
  }
  return md;
}

}  // namespace faultline::campaign
