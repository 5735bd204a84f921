#pragma once
/// @file
/// The JSONL plan-trace format (README "Trace format") read into an
/// isolation::Trace, and replay results written as JSON.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "faultline/isolation/trace.h"

namespace faultline::tools {

/// A fault that was injected when the trace was recorded. Informative only: it is
/// never given to the isolator, only printed beside its result.
struct TraceTruth {
  std::string type;
  std::string target;
  std::string note;
};

struct TraceFile {
  std::string name;
  isolation::Trace trace;
  std::vector<TraceTruth> truth;
};

/// Reads a JSONL trace. Throws InputError naming the file, line and key for a
/// malformed line, an unknown key or event, or an unknown object name.
TraceFile LoadTraceFile(const std::string& path);

nlohmann::json ToJson(const isolation::IsolationResult& result);
nlohmann::json ToJson(const isolation::ReplayResult& result);

}  // namespace faultline::tools
