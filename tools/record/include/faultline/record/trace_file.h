#pragma once
/// @file
/// The JSONL plan-trace format (README "Trace format"): typed events (isolation::TraceEvent)
/// written by the episode loop and read back by `faultline isolate`, one writer and one
/// reader; and replay results written as JSON.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "faultline/isolation/trace.h"

namespace faultline::record {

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
  /// The line of each event of trace.events (a tick's `repeat` copies share one), so that
  /// a replay error (isolation::ReplayError::event) can name its line.
  std::vector<int> lines;
};

/// Reads a JSONL trace. Throws InputError naming the file, line and key for a
/// malformed line, an unknown key or event, an unknown object name, or a plan of more
/// than isolation::kDefaultMaxNodes actions.
TraceFile LoadTraceFile(const std::string& path);
/// The same reader over `text` that came from `source_name` (used in messages).
TraceFile ParseTrace(const std::string& text, const std::string& source_name);

/// The header line (`"event": "episode"`) of a trace over `objects` (no truth: a trace
/// written in the loop never carries ground truth).
std::string TraceHeaderLine(const std::string& name, const std::vector<std::string>& objects);

/// One event as a trace line ('\n'-terminated); `objects` names the Observation ids.
/// LoadTraceFile reads it back to an equal event.
std::string TraceEventLine(const isolation::TraceEvent& event, const std::vector<std::string>& objects);

nlohmann::json ToJson(const isolation::IsolationResult& result);
nlohmann::json ToJson(const isolation::ReplayResult& result);

}  // namespace faultline::record
