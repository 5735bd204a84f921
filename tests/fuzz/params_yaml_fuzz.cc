// Fuzz target: the isolator parameter YAML reader (isolation::ParseParams).
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "faultline/isolation/isolator.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/isolation/strict_yaml.h"
#include "faultline/record/trace_file.h"
#include "fuzz_targets.h"

namespace faultline::fuzz {

int ParamsYamlInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  isolation::IsolatorParams params;
  try {
    params = isolation::ParseParams(text, "fuzz.yaml");
  } catch (const yaml::YamlError&) {
    return 0;  // the documented refusal
  }
  // Accepted parameters are valid: the model builds (it throws std::invalid_argument only
  // for what ValidateParams refuses, which ParseParams has checked) ...
  static const record::TraceFile trace =
      record::LoadTraceFile(FAULTLINE_SOURCE_DIR "/scenarios/traces/transport_two_faults.jsonl");
  const isolation::IsolatorModel model(params, trace.trace.objects);
  // ... the writer's output reads back equal ...
  const isolation::IsolatorParams again = isolation::ParseParams(isolation::WriteParams(params, "fuzz"), "written.yaml");
  if (isolation::WriteParams(again, "fuzz") != isolation::WriteParams(params, "fuzz")) std::abort();
  // ... and a recorded trace replays; a relation table without the trace's actions is a
  // documented refusal (ReplayError / std::invalid_argument).
  try {
    (void)isolation::Replay(model, trace.trace);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace faultline::fuzz

#ifndef FAULTLINE_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return faultline::fuzz::ParamsYamlInput(data, size);
}
#endif
