#pragma once
/// @file
/// `faultline replay`: one episode of a recorded campaign run again by itself. Episode k
/// is a pure function of the campaign and k (DeriveEpisode), so its replayed record must
/// equal the stored one in every field but the machine's (wall time, worker); a
/// difference means the build, the campaign's files or the determinism changed. The same
/// episode can also run without some of its faults (a counterfactual): everything else
/// about it, the seeds, the jitter and the other faults, stays as drawn.

#include <functional>
#include <optional>
#include <string>
#include <vector>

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
  /// Without faults taken out, a difference means the episode did not replay.
  std::optional<std::string> difference;
  /// The faults taken out (`without_faults`), as the stored record has them; empty for a
  /// plain replay.
  std::vector<record::FaultTruth> removed;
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
/// `without_faults` (indices into the episode's faults, in the order its record lists them)
/// runs the episode without those faults: the counterfactual of record::
/// CounterfactualComparison. An index beyond the episode's faults, or one given twice, is
/// an InputError naming the episode and how many faults it has.
ReplayOutcome ReplayEpisode(const std::string& dir, int episode, const testbed::EpisodeOptions& options = {},
                            bool allow_changed_files = false, const std::vector<int>& without_faults = {});

/// The causes of a scored episode with a detection (indices into its faults): its
/// manifested faults begun at or before the detection, as the report counts them.
std::vector<int> EpisodeCauses(const record::EpisodeRecord& record);

/// One cause of an episode with two or more, read against the same episode run without it.
struct CauseWithout {
  int episode = 0;
  int fault = 0;            ///< its index in the record's faults
  record::FaultTruth truth;  ///< as the stored record has it
  std::string model;        ///< its isolator model (record::FaultModelName)
  std::vector<record::FaultTruth> other_causes;
  double probability = 0.0;  ///< `exact`'s, stored (0 when its model was no candidate)
  bool named = false;        ///< ... at or above the record's threshold
  /// `exact`'s without it; nullopt when the episode then detected nothing.
  std::optional<double> probability_without;
  bool own_symbols_same = false;  ///< its model's symbols the same (record::FirstSymbolDifference)
  bool all_symbols_same = false;  ///< every model's
  bool detection_same = false;    ///< the same failed action, check, object and time
};

struct CausesWithout {
  std::string campaign;  ///< its name
  int episodes = 0;      ///< episodes with two or more causes
  std::vector<CauseWithout> causes;  ///< episode order, then fault order
};

/// Called before each run (done so far, how many in all, the episode) and once at the end
/// (episode -1).
using CausesProgress = std::function<void(int done, int total, int episode)>;

/// Runs every scored, detected episode of the campaign recorded in `dir` that has two or
/// more causes (EpisodeCauses) once without each cause (as ReplayEpisode with that fault in
/// `without_faults`) and reads it against the stored record. The campaign's files must be
/// the recorded ones (RecordedCampaign without `changed`): the stored isolation then comes
/// from the same parameters as the counterfactual's. Throws InputError as ReplayEpisode.
CausesWithout RunCausesWithout(const std::string& dir, const CausesProgress& progress = {});

/// The study as Markdown: what it measures, per episode whether every cause was named and
/// whether a cause left its own model's symbols (or every model's) and the detection
/// unchanged, the bounds that puts on an isolator reading the records, and one row per
/// cause (with its fault index, for `replay --without-fault`). `dir` is named in the
/// commands it gives.
std::string CausesWithoutReport(const CausesWithout& study, const std::string& dir);

}  // namespace faultline::campaign
