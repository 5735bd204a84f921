#include "faultline/campaign/replay.h"

#include <filesystem>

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

ReplayOutcome ReplayEpisode(const std::string& dir, int episode, const testbed::EpisodeOptions& options,
                            bool allow_changed_files) {
  ReplayOutcome out;
  const Campaign campaign = RecordedCampaign(dir, allow_changed_files ? &out.changed_files : nullptr);
  out.params = campaign.params;
  if (episode < 0 || episode >= campaign.episodes) {
    throw InputError(fmt::format("{}: no episode {} (the campaign has episodes 0 to {})", dir, episode,
                                 campaign.episodes - 1));
  }
  bool found = false;
  for (const std::string& file : record::RecordInputFiles({dir})) {
    std::vector<int> lines;
    const std::vector<record::EpisodeRecord> records = record::ReadRecordsFile(file, &lines);
    for (std::size_t i = 0; i < records.size() && !found; ++i) {
      if (records[i].episode != episode) continue;
      out.stored = records[i];
      out.stored_where = fmt::format("{}:{}", file, lines[i]);
      found = true;
    }
  }
  if (!found) throw InputError(fmt::format("{}: episode {} has no record in its results files", dir, episode));
  const EpisodeSpec spec = DeriveEpisode(campaign, episode);
  testbed::EpisodeRunner runner(campaign.params, learned::LoadForestBeside(campaign.params_resolved_path));
  out.replayed = runner.Run(EpisodeScenario(campaign, spec), spec.seed, episode, options);
  out.difference = record::FirstDifference(out.stored, out.replayed);
  return out;
}

}  // namespace faultline::campaign
