// Fuzz target: the episode-record reader (record::ParseRecordLine, i.e. FromJson over
// one JSON line), as scoring, calibration, merge and resume use it.
#include <cstdlib>
#include <string>

#include "faultline/common/input_error.h"
#include "faultline/record/episode_record.h"
#include "fuzz_targets.h"

namespace faultline::fuzz {

int EpisodeRecordInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  record::EpisodeRecord r;
  try {
    r = record::ParseRecordLine(text, "fuzz.jsonl:1");
  } catch (const InputError&) {
    return 0;  // the documented refusal
  }
  // An accepted record (of any schema) writes as the current schema and reads back equal,
  // but for the schema it remembers having been read from.
  const nlohmann::json written = record::ToJson(r);
  record::EpisodeRecord again = record::FromJson(written, "round trip");
  if (again.schema != record::kEpisodeSchema) std::abort();
  again.schema = r.schema;
  if (!(again == r) || record::ToJson(again) != written) std::abort();
  return 0;
}

}  // namespace faultline::fuzz

#ifndef FAULTLINE_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return faultline::fuzz::EpisodeRecordInput(data, size);
}
#endif
