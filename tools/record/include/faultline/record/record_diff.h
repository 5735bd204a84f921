#pragma once
/// @file
/// Whether two episode records say the same, and where they first do not: `faultline
/// replay` compares an episode run again with its stored record.

#include <optional>
#include <string>

#include "faultline/record/episode_record.h"

namespace faultline::record {

/// The first field in which `stored` and `replayed` differ, over their ToJson
/// (common::FirstJsonDifference: keys in sorted order, arrays by index), as
/// "isolation.exact[0].probability: stored 0.71, replayed 0.69"; nullopt when they agree.
/// The fields that depend on the machine and the worker pool, not on the episode, are not
/// compared: `wall_time_s`, `worker` and `profile`. Numbers compare exactly: an episode is a function
/// of its inputs and the build.
std::optional<std::string> FirstDifference(const EpisodeRecord& stored, const EpisodeRecord& replayed);

}  // namespace faultline::record
