// Whether a manifested fault's model saw evidence of it (scoring/evidence.h), on hand-built
// records against the likelihood ratios of the hand-set parameters read off the file by hand:
// gripper `empty` 0.15 / 0.01 and external `gone` 0.30 / 0.02 speak for failure; `holding`,
// `as_expected`, `consistent` speak against it; `unobserved` is tied.
#include "faultline/scoring/evidence.h"

#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "pick_up_record.h"

namespace faultline::scoring::internal {
namespace {

using testing::Handset;

record::FaultTruth Fault(const std::string& type, const std::string& target, double start_s, bool manifested = true) {
  record::FaultTruth f;
  f.type = type;
  f.target = target;
  f.started = true;
  f.start_s = start_s;
  f.manifested = manifested;
  return f;
}

// The shared pick-up (detected by `held` at 0.3 s), then the diagnostic look at 0.5 s, in
// which the box is gone and the hand empty.
record::EpisodeRecord PickUpRecord(std::vector<record::FaultTruth> faults, int episode = 0) {
  record::EpisodeRecord r = testing::PickUpRecord();
  r.episode = episode;
  record::ActionFeatures look;
  look.action_index = 1;
  look.times_s = {0.5};
  look.models = {{"Vision(box)", "0"}, {"Gripper(Robot)", "3"}, {"ExternalEvent", "3"}, {"Localization(Robot)", "1"}};
  r.features.push_back(look);
  r.faults = std::move(faults);
  return r;
}

std::vector<FaultEvidence> Evidence(const record::EpisodeRecord& r) {
  const isolation::IsolatorModel model(Handset(), {"box"});
  return SymbolEvidence(r, model, "test");
}

TEST(SymbolEvidence, ATickSinceTheStartThatFavoursFailureIsEvidence) {
  // The gripper's `empty` at 0.2 s follows its start at 0.15 s: seen by the detection. The
  // unmanifested localization fault is not listed.
  const auto e = Evidence(PickUpRecord({Fault("gripper", "robot", 0.15), Fault("localization", "robot", 0.0, false)}));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].model, "Gripper(Robot)");
  EXPECT_EQ(e[0].type, "gripper");
  EXPECT_TRUE(e[0].by_detection);
  EXPECT_TRUE(e[0].by_end);
}

TEST(SymbolEvidence, TicksBeforeTheStartDoNotCountAndTheLookCountsOnlyAtTheEnd) {
  // Started after the detection: only the look's `empty` is its evidence.
  auto e = Evidence(PickUpRecord({Fault("gripper", "robot", 0.35)}));
  EXPECT_FALSE(e[0].by_detection);
  EXPECT_TRUE(e[0].by_end);
  // External from the start: `as_expected` speaks against it until the look shows the box gone.
  e = Evidence(PickUpRecord({Fault("external", "box", 0.0)}));
  EXPECT_EQ(e[0].model, "ExternalEvent");
  EXPECT_FALSE(e[0].by_detection);
  EXPECT_TRUE(e[0].by_end);
  // Vision saw only `unobserved`, tied across the latents: no evidence at all.
  e = Evidence(PickUpRecord({Fault("vision", "box", 0.0)}));
  EXPECT_EQ(e[0].model, "Vision(box)");
  EXPECT_FALSE(e[0].by_detection);
  EXPECT_FALSE(e[0].by_end);
  // Without a detection nothing is replayed: listed, no evidence.
  record::EpisodeRecord quiet = PickUpRecord({Fault("gripper", "robot", 0.15)});
  quiet.detection.reset();
  quiet.features.pop_back();
  e = Evidence(quiet);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_FALSE(e[0].by_end);
}

TEST(SymbolEvidence, FeaturesThatDoNotFitTheParametersAreRefusedByWhere) {
  record::EpisodeRecord r = PickUpRecord({Fault("gripper", "robot", 0.15)});
  r.features[0].models["Gripper(Robot)"] = "13";  // two symbols for three ticks
  try {
    Evidence(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test"), std::string::npos) << e.what();
  }
}

TEST(ScoreEvidence, CountsByClassForOneAndSeveralFaultsOverTheDetectedEpisodes) {
  const std::vector<record::EpisodeRecord> records = {
      PickUpRecord({Fault("gripper", "robot", 0.15)}, 0),                             // one fault, seen
      PickUpRecord({Fault("vision", "box", 0.0)}, 1),                                 // one fault, unseen
      PickUpRecord({Fault("gripper", "robot", 0.15), Fault("external", "box", 0.0)}, 2),  // both at the end
      PickUpRecord({Fault("gripper", "robot", 0.15), Fault("vision", "box", 0.0)}, 3),    // vision never
      PickUpRecord({Fault("gripper", "robot", 0.15)}, 4),                             // not detected: skipped
  };
  const EvidenceScore s = ScoreEvidence(records, {}, {0, 1, 2, 3}, Handset());
  EXPECT_EQ(s.single.at("gripper").faults, 1);
  EXPECT_EQ(s.single.at("gripper").by_detection, 1);
  EXPECT_EQ(s.single.at("vision").faults, 1);
  EXPECT_EQ(s.single.at("vision").by_end, 0);
  EXPECT_EQ(s.multi.at("gripper").faults, 2);
  EXPECT_EQ(s.multi.at("gripper").by_detection, 2);
  EXPECT_EQ(s.multi.at("external").by_detection, 0);
  EXPECT_EQ(s.multi.at("external").by_end, 1);
  EXPECT_EQ(s.multi.at("vision").by_end, 0);
  EXPECT_EQ(s.multi_episodes, 2);
  EXPECT_EQ(s.multi_every_by_detection, 0);
  EXPECT_EQ(s.multi_every_by_end, 1);
}

// Causes are the faults begun by the detection (0.3 s): record 2's external event, begun in
// the look at 0.4 s and seen there, makes it an episode of two faults but of one cause.
TEST(ScoreEvidence, EpisodesOfTwoCausesLeaveOutAFaultBegunAfterTheDetection) {
  const std::vector<record::EpisodeRecord> records = {
      PickUpRecord({Fault("gripper", "robot", 0.15), Fault("external", "box", 0.0)}, 0),  // both causes, both seen
      PickUpRecord({Fault("gripper", "robot", 0.15), Fault("vision", "box", 0.0)}, 1),    // vision never seen
      PickUpRecord({Fault("gripper", "robot", 0.15), Fault("external", "box", 0.4)}, 2),  // one cause
  };
  const EvidenceScore s = ScoreEvidence(records, {}, {0, 1, 2}, Handset());
  EXPECT_EQ(s.multi_episodes, 3);
  EXPECT_EQ(s.multi_every_by_end, 2);  // 0 and 2
  EXPECT_EQ(s.multi_cause_episodes, 2);
  EXPECT_EQ(s.multi_every_cause_by_end, 1);  // 0
  const std::vector<FaultEvidence> later = Evidence(records[2]);
  ASSERT_EQ(later.size(), 2u);
  EXPECT_TRUE(later[0].cause);
  EXPECT_FALSE(later[1].cause);
  EXPECT_TRUE(later[1].by_end);
}

}  // namespace
}  // namespace faultline::scoring::internal
