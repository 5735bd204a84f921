#pragma once
/// @file
/// `faultline campaign`: runs a campaign's episodes in a pool of worker processes
/// (DESIGN.md section 8).
///
/// Processes: the parent loads and validates the campaign (scenarios, parameters,
/// URDFs), then forks J workers. Each worker builds its own EpisodeRunner after the
/// fork (hence its own OSMesa context; LP_NUM_THREADS=0 unless set, so llvmpipe
/// rasterises on the worker's own thread and does not oversubscribe); the parent never creates a GL context. Tasks (episode indices)
/// go to idle workers over a pipe, records come back over another, one JSON line
/// each. Episode k runs with DeriveEpisode(campaign, k) alone, so records do not
/// depend on J, on the order of completion or on sharding.
///
/// Watchdog: an episode running longer than timeout_s (wall clock) has its worker
/// killed (SIGKILL) and is recorded with status `timeout`. A worker that dies during
/// an episode (signal, abnormal exit) is recorded as `crashed` with the reason
/// ("worker killed by signal SIGSEGV (Segmentation fault)"). Both get a respawned
/// worker; neither stops the campaign. Such records have the episode schema of
/// faultline/record/episode_record.h with the planned faults (started/manifested false), empty actions,
/// null detection/isolation/latency and the reason in invalid_reason. An exception
/// thrown by EpisodeRunner::Run is recorded the same way as `crashed` with
/// "exception: <what>". A worker that fails before its first episode (its
/// EpisodeRunner cannot be built) ends the campaign with an error.
///
/// Files in --out DIR:
///   campaign.json   {"format": "faultline-campaign/1", "version", "hash", "source",
///                    "campaign": ResolvedJson}; hash = Fnv1a64Hex of the dump of
///                   {"campaign", "version"} (the source path is not hashed), written
///                   atomically. An existing campaign.json with another hash is an error.
///   episodes.jsonl, or episodes.shard-I-of-N.jsonl with --shard I/N: one record per
///                   finished episode in completion order, appended by the parent
///                   with one write() per line and fsync. Without --resume the file
///                   must not hold records yet; with --resume a truncated last line is
///                   cut off and only the missing indices run; a kept record must be the
///                   campaign's episode (its scenario and seed those DeriveEpisode gives
///                   its index). Every index exactly once.
///   the report (scoring/report.h) after a complete unsharded campaign.
/// Sharding: --shard I/N runs exactly the indices k in [0, episodes) with k % N == I.
///
/// Progress on `log`: a bar with rate and ETA when it is a terminal, else a plain line
/// every 10 s and at the end.
/// SIGINT/SIGTERM: workers are killed, complete lines are kept, RunCampaign returns
/// with interrupted_by set (the command then exits by that signal: 130/143).
///
/// Test-only hooks (read by the `campaign` command from the environment and printed
/// as a warning when set; nothing else reads them):
///   FAULTLINE_TEST_CRASH_EPISODE=k[,k...]  the worker raises SIGSEGV instead of running k
///   FAULTLINE_TEST_HANG_EPISODE=k[,k...]   the worker sleeps forever instead of running k

#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "faultline/campaign/campaign_spec.h"
#include "faultline/record/episode_record.h"

namespace faultline::campaign {

struct TestHooks {
  std::set<int> crash_episodes;
  std::set<int> hang_episodes;
  bool empty() const { return crash_episodes.empty() && hang_episodes.empty(); }
};

/// Reads FAULTLINE_TEST_CRASH_EPISODE and FAULTLINE_TEST_HANG_EPISODE. Throws
/// InputError on a malformed value.
TestHooks TestHooksFromEnvironment();

struct CampaignOptions {
  std::string campaign_path;
  std::string out_dir;
  std::optional<int> episodes;  ///< overrides the file's episode count
  std::optional<testbed::ControlMode> control;  ///< overrides the file's control mode
  int jobs = 1;
  bool resume = false;
  int shard_index = 0;
  int shard_count = 1;
  bool progress_is_terminal = false;
  bool profile = false;  ///< every record gets its episode's profile (EpisodeOptions::profile)
  TestHooks hooks;
};

struct CampaignOutcome {
  int shard_episodes = 0;  ///< indices of this shard
  int already_done = 0;    ///< found in the results file (--resume)
  int run = 0;             ///< finished in this run
  std::map<std::string, int> by_status;  ///< of every record in the file
  int interrupted_by = 0;  ///< the signal that stopped the campaign, or 0
  std::string results_path;
};

/// "episodes.jsonl" for one shard, else "episodes.shard-I-of-N.jsonl".
std::string ResultsFileName(int shard_index, int shard_count);

/// The campaign.json object (see the file comment).
nlohmann::json CampaignFileJson(const Campaign& campaign);

/// A record for an episode that produced none (crashed, timeout).
record::EpisodeRecord SyntheticRecord(const Campaign& campaign, const EpisodeSpec& spec, const std::string& status,
                                      const std::string& reason, double wall_time_s);

/// Runs the campaign. Throws InputError / YamlError on bad input or an unusable
/// output directory, std::runtime_error when a worker cannot start.
CampaignOutcome RunCampaign(const CampaignOptions& options, std::ostream& log);

}  // namespace faultline::campaign
