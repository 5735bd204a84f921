#pragma once
// Private to scoring: the one code path that feeds a record's features to the isolators
// step by step (scoring/reisolation.h says why this reproduces the episode loop). Both
// Reisolate and the belief timeline go through it, so the timeline at the detection is
// the re-isolated result by construction.

#include <cstddef>
#include <functional>
#include <string>

#include "faultline/isolation/isolator.h"
#include "faultline/record/episode_record.h"

namespace faultline::scoring::internal {

/// One step of a record's features as ReplayFeatures feeds it.
struct ReplayStep {
  const record::ActionFeatures* features = nullptr;
  std::string action;      ///< the plan action's text, or "observe(<object>)" for the look
  bool detecting = false;  ///< the detecting action: ObserveDetection follows its EndAction
  bool look = false;       ///< the diagnostic look (the last step fed)
};

/// What the caller sees of the replay. Either may be empty.
struct ReplayHooks {
  /// After the isolators took tick `tick` of `step` (the action still open).
  std::function<void(const ReplayStep& step, std::size_t tick, const isolation::IsolatorState& state)> tick;
  /// After the step's EndAction and, for the detecting action, ObserveDetection.
  std::function<void(const ReplayStep& step, const isolation::IsolatorState& state)> step_end;
};

/// The model of `record`'s episode: `params` over the record's objects.
isolation::IsolatorModel ReplayModel(const record::EpisodeRecord& record, const isolation::IsolatorParams& params);

/// Feeds `record`'s features, in order, to a fresh isolator state of `model` (one plan):
/// BeginAction, UpdateSymbols per tick, EndAction, and ObserveDetection after the
/// detecting action; stops after the diagnostic look. Throws InputError naming `where`
/// for features that do not fit (Reisolate's list), and when the record has a detection
/// but no features of the detecting action.
void ReplayFeatures(const record::EpisodeRecord& record, const isolation::IsolatorModel& model,
                    const std::string& where, const ReplayHooks& hooks);

}  // namespace faultline::scoring::internal
