#pragma once
/// @file
/// `faultline merge DIR... --out DIR2`: joins the results of a sharded campaign.
/// Every DIR must hold a campaign.json; all of them must carry the same hash (the
/// same resolved campaign and build version). Every results file of every DIR
/// (episodes.jsonl and episodes.shard-I-of-N.jsonl) is read; a truncated last line
/// is ignored with a warning (its episode then counts as missing). Every index
/// 0..episodes-1 must be present exactly once: otherwise InputError naming the
/// missing and duplicated indices as compact ranges ("missing episodes 3, 7-9").
/// Writes DIR2/campaign.json, DIR2/episodes.jsonl (records sorted by index, written
/// atomically) and the report.

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace faultline::results {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
};

struct MergeOutcome {
  int episodes = 0;
  std::map<std::string, int> by_status;
};

MergeOutcome Merge(const MergeOptions& options, std::ostream& log);

}  // namespace faultline::results
