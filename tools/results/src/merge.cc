#include "faultline/results/merge.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/results/campaign_report.h"
#include "faultline/results/results_file.h"

namespace faultline::results {
MergeOutcome Merge(const MergeOptions& options, std::ostream& log) {
  if (options.dirs.empty()) throw InputError("merge: no input directories");
  std::optional<CampaignIdentity> first;
  std::string first_dir;
  std::vector<std::string> files;
  for (const std::string& dir : options.dirs) {
    const std::filesystem::path path = std::filesystem::path(dir) / "campaign.json";
    if (!std::filesystem::exists(path)) {
      throw InputError(path.string() + ": missing (is " + dir + " a campaign output directory?)");
    }
    CampaignIdentity id = ReadCampaignIdentity(path.string());
    if (!first) {
      first = std::move(id);
      first_dir = dir;
    } else if (id.hash != first->hash) {
      throw InputError(fmt::format("merge: {} and {} come from different campaigns (campaign.json hash {} vs {})",
                                   first_dir, dir, first->hash, id.hash));
    }
    static const std::regex kName(R"(episodes(\.shard-[0-9]+-of-[0-9]+)?\.jsonl)");
    std::vector<std::string> here;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), kName)) {
        here.push_back(entry.path().string());
      }
    }
    std::sort(here.begin(), here.end());
    if (here.empty()) log << "merge: warning: " << dir << " holds no results file\n";
    files.insert(files.end(), here.begin(), here.end());
  }
  const int episodes = first->episodes;

  struct Found {
    record::EpisodeRecord record;
    std::string line;
  };
  std::vector<std::vector<Found>> by_index(static_cast<std::size_t>(episodes));
  std::vector<std::vector<std::string>> where(static_cast<std::size_t>(episodes));
  for (const std::string& f : files) {
    ResultsContents c = ReadResults(f);
    if (c.truncated_tail()) {
      log << fmt::format("merge: warning: ignoring a truncated last line of {} ({} bytes)\n", f,
                         c.file_bytes - c.complete_bytes);
    }
    for (std::size_t i = 0; i < c.records.size(); ++i) {
      const int k = c.records[i].episode;
      if (k < 0 || k >= episodes) {
        throw InputError(fmt::format("{}:{}: episode {} is outside the campaign's 0-{}", f, i + 1, k, episodes - 1));
      }
      by_index[static_cast<std::size_t>(k)].push_back({std::move(c.records[i]), std::move(c.lines[i])});
      where[static_cast<std::size_t>(k)].push_back(f);
    }
  }
  std::vector<int> missing, duplicated;
  for (int k = 0; k < episodes; ++k) {
    const std::size_t n = by_index[static_cast<std::size_t>(k)].size();
    if (n == 0) missing.push_back(k);
    if (n > 1) duplicated.push_back(k);
  }
  if (!missing.empty() || !duplicated.empty()) {
    std::string msg = fmt::format("merge: campaign '{}' ({} episodes, {} results file(s)) is incomplete:",
                                  first->name, episodes, files.size());
    if (!missing.empty()) {
      msg += fmt::format(" missing episodes {} ({} of {});", FormatRanges(missing), missing.size(), episodes);
    }
    if (!duplicated.empty()) {
      const std::vector<std::string>& w = where[static_cast<std::size_t>(duplicated.front())];
      msg += fmt::format(" duplicated episodes {} (e.g. {} in {} and {});", FormatRanges(duplicated),
                         duplicated.front(), w[0], w[1]);
    }
    msg.pop_back();
    throw InputError(msg);
  }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw InputError(options.out_dir + ": cannot create the output directory: " + ec.message());
  const std::filesystem::path out(options.out_dir);
  MergeOutcome outcome;
  outcome.episodes = episodes;
  std::vector<record::EpisodeRecord> records;
  std::string text;
  for (auto& v : by_index) {
    ++outcome.by_status[v.front().record.status];
    text += v.front().line + "\n";
    records.push_back(std::move(v.front().record));
  }
  common::WriteFileAtomic((out / "campaign.json").string(), first->text);
  common::WriteFileAtomic((out / "episodes.jsonl").string(), text);
  std::string statuses;
  for (const auto& [s, n] : outcome.by_status) statuses += fmt::format(" {} {}", s, n);
  log << fmt::format("merge: {} episodes from {} file(s) written to {};{}\n", episodes, files.size(),
                     (out / "episodes.jsonl").string(), statuses);
  WriteCampaignReport(options.out_dir, records, log);
  return outcome;
}

}  // namespace faultline::results
