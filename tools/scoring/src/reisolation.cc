#include "faultline/scoring/reisolation.h"

#include "faultline/record/isolation_lists.h"
#include "feature_replay.h"

namespace faultline::scoring {

std::optional<record::Isolation> Reisolate(const record::EpisodeRecord& record, const isolation::IsolatorParams& params,
                                           const std::string& where) {
  if (!record.detection) return std::nullopt;
  const isolation::IsolatorModel model = internal::ReplayModel(record, params);
  std::optional<record::Isolation> out;
  internal::ReplayHooks hooks;
  hooks.step_end = [&](const internal::ReplayStep& step, const isolation::IsolatorState& state) {
    if (step.look) {
      out->at_detection = std::move(out->isolators);
      out->isolators = record::IsolateAll(model, state);
    } else if (step.detecting) {
      out = record::Isolation{params.threshold, record::IsolateAll(model, state), {}};
    }
  };
  internal::ReplayFeatures(record, model, where, hooks);
  return out;
}

}  // namespace faultline::scoring
