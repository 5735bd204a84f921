#pragma once
/// @file
/// `faultline replay`: one episode of a recorded campaign run again by itself. Episode k
/// is a pure function of the campaign and k (DeriveEpisode), so its replayed record must
/// equal the stored one in every field but the machine's (wall time, worker); a
/// difference means the build, the campaign's files or the determinism changed.

#include <optional>
#include <string>

#include "faultline/campaign/campaign_spec.h"
#include "faultline/record/episode_record.h"
#include "faultline/testbed/episode_loop.h"

namespace faultline::campaign {

/// The campaign that `dir`/campaign.json records, as it was run: loaded from its `source`
/// (resolved from the current directory, as the campaign command resolved it), with the
/// recorded episode count and control mode. Throws InputError naming the file when `dir`
/// or its campaign.json is missing or malformed or the source cannot be loaded. When the
/// campaign it loads differs from the recorded one (a scenario, the parameters or the
/// randomisation changed since), throws naming the first differing key, unless `changed`
/// is given: then that message goes there and the campaign as it loads now is returned.
Campaign RecordedCampaign(const std::string& dir, std::string* changed = nullptr);

struct ReplayOutcome {
  record::EpisodeRecord stored;    ///< from dir's results files
  std::string stored_where;        ///< "dir/episodes.jsonl:12"
  record::EpisodeRecord replayed;  ///< this run
  /// The isolator parameters the replay ran with (the campaign's).
  isolation::IsolatorParams params;
  /// record::FirstDifference(stored, replayed); nullopt when the replay equals the record.
  std::optional<std::string> difference;
  /// With `allow_changed_files`: how the campaign's files differ from the recorded ones
  /// (RecordedCampaign); empty when they do not.
  std::string changed_files;
};

/// Runs episode `episode` of the campaign recorded in `dir` again (RecordedCampaign,
/// DeriveEpisode, EpisodeScenario) with `options` (debug frames, an observer such as the
/// episode video) and compares the record with the stored one. Throws InputError when the
/// episode is not in the campaign or has no stored record, or a results file holds a line
/// that is not an episode record (naming file:line), and when the campaign's files changed
/// unless `allow_changed_files` (then the episode runs with the files as they are now: the
/// same episode when only the isolator's parameters changed, which act on nothing the robot
/// does before isolating, so its video still shows the recorded run).
ReplayOutcome ReplayEpisode(const std::string& dir, int episode, const testbed::EpisodeOptions& options = {},
                            bool allow_changed_files = false);

}  // namespace faultline::campaign
