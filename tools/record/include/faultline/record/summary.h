#pragma once
/// @file
/// The human-readable summary of one episode record (what `faultline run` prints to stderr):
/// the action trace with the monitor's verdict beside the ground truth, the detected
/// failure, the top candidates of every isolator and the injected faults (a manifested
/// one is consequential or latent, FillConsequences).

#include <ostream>

#include "faultline/record/episode_record.h"

namespace faultline::record {

void PrintEpisodeSummary(const EpisodeRecord& record, std::ostream& out);

}  // namespace faultline::record
