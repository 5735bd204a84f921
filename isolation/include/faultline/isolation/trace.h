#pragma once
/// @file
/// A recorded plan execution (actions, per-tick predicates and expectations,
/// monitor verdicts) and its replay through the isolator. A real robot records
/// the same events live; the JSONL reader lives in tools/.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "faultline/isolation/isolator.h"

namespace faultline::isolation {

/// The monitor's verdict on an action (DESIGN.md section 2).
enum class ActionStatus { kInExecution, kSuccess, kFailure };
std::string_view ActionStatusKey(ActionStatus status);  ///< "inExecution", "success", "failure"

struct PlanStartEvent {};
struct ActionStartEvent {
  int index = 0;
  std::string action;
  std::vector<std::string> args;  ///< as written: object names or location names
  double time_s = 0.0;
};
struct TickEvent {
  Observation observation;
  Expectation expectation;
};
struct ActionEndEvent {
  int index = 0;
  ActionStatus status = ActionStatus::kSuccess;
  double time_s = 0.0;
  /// A failure: the monitor's check that found it (ObserveDetection); empty when the
  /// trace does not say.
  std::string check;
};
using TraceEvent = std::variant<PlanStartEvent, ActionStartEvent, TickEvent, ActionEndEvent>;

struct Trace {
  std::vector<std::string> objects;  ///< object names; Observation ids index this list
  std::vector<TraceEvent> events;
};

/// What happened to one action during the replay.
struct ActionRecord {
  int index = 0;
  std::string action;
  std::vector<std::string> args;
  ActionStatus status = ActionStatus::kInExecution;
  double start_time_s = 0.0;
  double end_time_s = 0.0;
  int num_ticks = 0;
  std::vector<std::string> related;  ///< names of the instances it activated
};

struct ReplayResult {
  std::vector<ActionRecord> actions;
  bool failure_detected = false;
  int failed_action = -1;
  double detection_time_s = 0.0;
  IsolationResult paper;  ///< isolation in paper mode (empty without a failure)
  IsolationResult exact;  ///< isolation in exact mode (empty without a failure)
  IsolationResult flat;           ///< flat-HMM baseline
  IsolationResult relation_only;  ///< relation-table baseline
  /// A diagnostic look followed the failure: an action `observe` right after the failed one,
  /// whose ticks the four results above include. Then these are the four at detection.
  bool looked = false;
  IsolationResult paper_at_detection;
  IsolationResult exact_at_detection;
  IsolationResult flat_at_detection;
  IsolationResult relation_only_at_detection;
};

/// The action name of the diagnostic look's step.
inline constexpr const char* kObserveAction = "observe";

/// An inconsistent trace, at one of its events.
class ReplayError : public std::invalid_argument {
 public:
  ReplayError(std::size_t event, const std::string& message)
      : std::invalid_argument(message), event_(event) {}
  /// Index into Trace::events of the event that could not be replayed.
  std::size_t event() const { return event_; }

 private:
  std::size_t event_;
};

/// Replays `trace` until the first failed action (the episode stops there, as in
/// Algorithm 1), and through the diagnostic look (an `observe` action) when one follows
/// it, and isolates in both modes and with both baselines. The model's object list must
/// equal the trace's (else std::invalid_argument). Throws ReplayError for an inconsistent
/// trace (an action end without a start, mismatched indices, a plan or an action starting
/// while an action runs, an unknown action, more related actions than the model's
/// max_nodes).
ReplayResult Replay(const IsolatorModel& model, const Trace& trace);

}  // namespace faultline::isolation
