// Fuzz target: the JSONL plan-trace reader (record::ParseTrace, the reader behind
// LoadTraceFile and `faultline isolate`), then the replay of what it accepts.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "faultline/common/input_error.h"
#include "faultline/isolation/isolator.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/record/trace_file.h"
#include "fuzz_targets.h"

namespace faultline::fuzz {

int TraceFileInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  record::TraceFile file;
  try {
    file = record::ParseTrace(text, "fuzz.jsonl");
  } catch (const InputError&) {
    return 0;  // the documented refusal
  }
  if (file.lines.size() != file.trace.events.size()) std::abort();
  static const isolation::IsolatorParams params =
      isolation::LoadParamsFile(FAULTLINE_SOURCE_DIR "/scenarios/params/default.yaml");
  // As `faultline isolate` does: the model refuses bad object lists, the replay an
  // inconsistent trace, both with std::invalid_argument (ReplayError is one).
  try {
    const isolation::IsolatorModel model(params, file.trace.objects);
    (void)record::ToJson(isolation::Replay(model, file.trace));
  } catch (const isolation::ReplayError& e) {
    if (e.event() >= file.lines.size()) std::abort();  // the CLI names file.lines.at(e.event())
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace faultline::fuzz

#ifndef FAULTLINE_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return faultline::fuzz::TraceFileInput(data, size);
}
#endif
