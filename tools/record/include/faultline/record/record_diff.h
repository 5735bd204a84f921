#pragma once
/// @file
/// Whether two episode records say the same, and where they first do not: `faultline
/// replay` compares an episode run again with its stored record, and with
/// `--without-fault` reads the same episode without some of its faults against it.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "faultline/record/episode_record.h"

namespace faultline::record {

/// The first field in which `stored` and `replayed` differ, over their ToJson
/// (common::FirstJsonDifference: keys in sorted order, arrays by index), as
/// "isolation.exact[0].probability: stored 0.71, replayed 0.69"; nullopt when they agree.
/// The fields that depend on the machine and the worker pool, not on the episode, are not
/// compared: `wall_time_s`, `worker` and `profile`. Numbers compare exactly: an episode is a function
/// of its inputs and the build.
std::optional<std::string> FirstDifference(const EpisodeRecord& stored, const EpisodeRecord& replayed);

/// Where the symbols one model read first differ between two records of an episode.
struct SymbolDifference {
  int action_index = 0;  ///< features' action index (the plan's count for the look)
  int tick = 0;          ///< tick within that action
  double time_s = 0.0;   ///< the tick's time in the record that has it
  /// The symbol names at that tick ("absent": the record has no such tick or model).
  std::string stored;
  std::string replayed;
};

/// The first tick at which `model`'s symbols (EpisodeRecord::features) differ between the
/// two records, actions in index order and ticks in time order, a model or tick only one of
/// them has included; nullopt when they read the same. Throws std::invalid_argument for a
/// model name that is none of the four types' (record::FaultModelName).
std::optional<SymbolDifference> FirstSymbolDifference(const EpisodeRecord& stored, const EpisodeRecord& replayed,
                                                      const std::string& model);

/// Every model either record has symbols for (EpisodeRecord::features), sorted by name.
std::set<std::string> FeatureModels(const EpisodeRecord& stored, const EpisodeRecord& replayed);

/// `isolator`'s probability of `model` in `record` (at the end of the diagnostic look):
/// nullopt when the record has no isolation or no such isolator, 0 when the model is not
/// among its candidates.
std::optional<double> CandidateProbability(const EpisodeRecord& record, const std::string& isolator,
                                           const std::string& model);

/// The same episode without the faults `removed` (their truth, as `stored` records them)
/// read against the stored one, for a person, one line each: both outcomes and detections;
/// for every model either record has symbols for, "same" or its FirstSymbolDifference; and
/// for each removed fault's model every isolator's probability in both (at the end of the
/// diagnostic look; "no isolation" without a detection). Symbols that do not change when a
/// fault is taken out are no evidence of it, for any isolator that reads them.
std::string CounterfactualComparison(const EpisodeRecord& stored, const EpisodeRecord& replayed,
                                     const std::vector<FaultTruth>& removed);

}  // namespace faultline::record
