#pragma once
// Shared by the scoring tests that replay a record's features: the hand-set parameters and
// one hand-built failed pick-up.
#include "faultline/isolation/params_yaml.h"
#include "faultline/record/episode_record.h"
#include "test_paths.h"

namespace faultline::scoring::testing {

inline isolation::IsolatorParams Handset() {
  return isolation::LoadParamsFile(faultline::testing::SourcePath("scenarios/params/handset.yaml"));
}

// pick-up(box) detected by `held` after two ticks: the hand empty while the box should be held.
inline record::EpisodeRecord PickUpRecord() {
  record::EpisodeRecord r;
  r.status = record::kFailed;
  r.objects = {{"box", {}, {}}};
  r.actions = {{"pick-up(box)", "failure", "failure", true, 0.0, 0.3, ""}};
  r.detection = record::Detection{0, "pick-up(box)", 0.3, "hand empty", "held", ""};
  record::ActionFeatures f;
  f.action_index = 0;
  f.times_s = {0.1, 0.2, 0.3};
  f.models = {{"Vision(box)", "000"}, {"Gripper(Robot)", "133"}, {"ExternalEvent", "111"},
              {"Localization(Robot)", "111"}};
  r.features = {f};
  return r;
}

}  // namespace faultline::scoring::testing
