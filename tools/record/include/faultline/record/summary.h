#pragma once
/// @file
/// The human-readable summary of one episode record (what `faultline run` prints to stderr):
/// the action trace with the monitor's verdict beside the ground truth, the detected
/// failure, the top candidates of every isolator and the injected faults (a manifested
/// one is consequential or latent, FillConsequences).

#include <ostream>
#include <string>

#include "faultline/record/episode_record.h"

namespace faultline::record {

void PrintEpisodeSummary(const EpisodeRecord& record, std::ostream& out);

/// Adds `profile` to `total` stage by stage (matched by name, new stages appended in order).
void AddProfile(const EpisodeProfile& profile, EpisodeProfile* total);

/// The profile as a Markdown table: per stage its wall time per episode and per tick [ms],
/// its share of the episode's wall time, its CPU time per episode and its calls per
/// episode; then "other" (the wall time no stage covers: the loop's own bookkeeping) and
/// the whole episode. `total` sums `episodes` episodes of `ticks` perception ticks in all.
std::string ProfileTable(const EpisodeProfile& total, int episodes, long ticks);

}  // namespace faultline::record
