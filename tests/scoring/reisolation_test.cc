// Re-isolating a record from its features (scoring/reisolation.h): what the loop would have
// isolated, and clear errors for features that do not fit the parameters. That it equals the
// loop on simulated episodes is tested in tests/testbed/episode_loop_test.cc.
#include "faultline/scoring/reisolation.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "pick_up_record.h"
#include "test_paths.h"

namespace faultline::scoring {
namespace {

using ::testing::HasSubstr;

using testing::Handset;
using testing::PickUpRecord;

std::string ExpectRefused(const record::EpisodeRecord& r, const isolation::IsolatorParams& p) {
  try {
    Reisolate(r, p, "runs/x/episodes.jsonl:3");
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("runs/x/episodes.jsonl:3"));
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(Reisolate, NamesTheGripperForAnEmptyHandAndListsEveryIsolator) {
  const std::optional<record::Isolation> iso = Reisolate(PickUpRecord(), Handset(), "test");
  ASSERT_TRUE(iso.has_value());
  for (const char* name : {"exact", "paper", "flat", "relation_only"}) ASSERT_EQ(iso->isolators.count(name), 1u) << name;
  EXPECT_EQ(iso->isolators.at("exact").front().model, "Gripper(Robot)");
  EXPECT_EQ(iso->isolators.at("exact").size(), 4u);  // every model of the one-object episode
  EXPECT_TRUE(iso->at_detection.empty());             // no diagnostic look in the features
  EXPECT_EQ(iso->threshold, Handset().threshold);
}

// The parameters' probability maps give each candidate's calibrated probability: a conditioned
// map divides the episode's scores by P(some model failed) = 1 - prod (1 - p) before its sigmoid
// (computed here by hand), an unconditioned one applies the sigmoid to the score alone.
TEST(Reisolate, CalibratedProbabilitiesAreTheScoresThroughTheMaps) {
  isolation::IsolatorParams p = Handset();
  p.probability_maps.paper = {0.5, -0.25, true};
  p.probability_maps.flat = {2.0, 0.5};
  const std::optional<record::Isolation> iso = Reisolate(PickUpRecord(), p, "test");
  ASSERT_TRUE(iso.has_value());
  const auto sigmoid = [](double slope, double intercept, double q) {
    return 1.0 / (1.0 + std::exp(-(slope * std::log(q / (1.0 - q)) + intercept)));
  };
  double none = 1.0;
  for (const record::Candidate& c : iso->isolators.at("paper")) none *= 1.0 - c.probability;
  ASSERT_LT(none, 1.0);
  int checked = 0;
  for (const record::Candidate& c : iso->isolators.at("paper")) {
    const double q = std::min(1.0, c.probability / (1.0 - none));
    if (q <= 1e-6 || q >= 1.0 - 1e-6) continue;  // the map reads the logit within +-logit(1 - 1e-6)
    EXPECT_NEAR(c.calibrated, sigmoid(0.5, -0.25, q), 1e-12) << c.model;
    ++checked;
  }
  for (const record::Candidate& c : iso->isolators.at("flat")) {
    if (c.probability <= 1e-6 || c.probability >= 1.0 - 1e-6) continue;
    EXPECT_NEAR(c.calibrated, sigmoid(2.0, 0.5, c.probability), 1e-12) << c.model;
    ++checked;
  }
  EXPECT_GE(checked, 2);
  for (const record::Candidate& c : iso->isolators.at("exact")) EXPECT_EQ(c.calibrated, c.probability) << c.model;
}

TEST(Reisolate, TheLookBecomesTheListsAfterItAndTheDetectionsMoveToAtDetection) {
  record::EpisodeRecord r = PickUpRecord();
  record::ActionFeatures look;
  look.action_index = 1;  // the plan's size
  look.times_s = {0.5, 0.6};
  look.models = {{"Vision(box)", "11"}, {"Gripper(Robot)", "00"}, {"ExternalEvent", "11"},
                 {"Localization(Robot)", "11"}};
  r.features.push_back(look);
  const std::optional<record::Isolation> with_look = Reisolate(r, Handset(), "test");
  const std::optional<record::Isolation> without = Reisolate(PickUpRecord(), Handset(), "test");
  ASSERT_TRUE(with_look && without);
  EXPECT_EQ(with_look->at_detection, without->isolators);
  EXPECT_NE(with_look->isolators, without->isolators);  // the look's ticks moved the beliefs
}

TEST(Reisolate, ARecordWithoutDetectionHasNoIsolation) {
  record::EpisodeRecord r = PickUpRecord();
  r.detection.reset();
  EXPECT_FALSE(Reisolate(r, Handset(), "test").has_value());
}

TEST(Reisolate, FeaturesThatDoNotFitTheParametersAreRefusedByName) {
  record::EpisodeRecord missing = PickUpRecord();
  missing.features[0].models.erase("ExternalEvent");
  EXPECT_THAT(ExpectRefused(missing, Handset()), HasSubstr("3 models recorded, the relation table relates 4"));

  record::EpisodeRecord renamed = PickUpRecord();
  renamed.features[0].models.erase("ExternalEvent");
  renamed.features[0].models["Vision(cup)"] = "000";
  EXPECT_THAT(ExpectRefused(renamed, Handset()), HasSubstr("no symbols of ExternalEvent"));

  record::EpisodeRecord outside = PickUpRecord();
  outside.features[0].models["Gripper(Robot)"] = "139";
  EXPECT_THAT(ExpectRefused(outside, Handset()), HasSubstr("tick 2"));

  record::EpisodeRecord short_column = PickUpRecord();
  short_column.features[0].models["Gripper(Robot)"] = "13";
  EXPECT_THAT(ExpectRefused(short_column, Handset()), HasSubstr("Gripper(Robot) has 2 symbols for 3 ticks"));

  record::EpisodeRecord unknown_check = PickUpRecord();
  unknown_check.detection->check = "teleport";
  EXPECT_THAT(ExpectRefused(unknown_check, Handset()), HasSubstr("'teleport'"));

  record::EpisodeRecord no_step = PickUpRecord();
  no_step.features.clear();
  EXPECT_THAT(ExpectRefused(no_step, Handset()), HasSubstr("no features of the detecting action 0"));

  isolation::IsolatorParams no_pick = Handset();
  no_pick.relations.erase("pick-up");
  EXPECT_THAT(ExpectRefused(PickUpRecord(), no_pick), HasSubstr("pick-up"));
}

}  // namespace
}  // namespace faultline::scoring
