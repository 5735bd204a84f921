#include "faultline/record/record_diff.h"

#include <nlohmann/json.hpp>

#include "faultline/common/json_diff.h"

namespace faultline::record {

std::optional<std::string> FirstDifference(const EpisodeRecord& stored, const EpisodeRecord& replayed) {
  nlohmann::json a = ToJson(stored);
  nlohmann::json b = ToJson(replayed);
  // What varies with the machine and the pool (EpisodeRecord::wall_time_s, worker, profile).
  for (const char* key : {"wall_time_s", "worker", "profile"}) {
    a.erase(key);
    b.erase(key);
  }
  return common::FirstJsonDifference(a, b, "stored", "replayed");
}

}  // namespace faultline::record
