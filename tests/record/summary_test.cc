// The episode summary `faultline run` prints: what it says about each injected fault.
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/record/episode_record.h"
#include "faultline/record/summary.h"

namespace faultline::record {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// move-to-obj succeeded, pick-up failed by the ground truth; no detection.
EpisodeRecord TwoActions() {
  EpisodeRecord r;
  r.scenario = "transport";
  r.status = kSucceeded;
  r.actions = {{"move-to-obj(red_box)", "success", "success", true, 0.0, 3.0, ""},
               {"pick-up(red_box)", "success", "failure", true, 3.0, 6.0, "grasp: nothing held"}};
  return r;
}

FaultTruth Fault(int onset_action, bool manifested) {
  FaultTruth f;
  f.type = "gripper";
  f.target = "robot";
  f.mode = "weak";
  f.onset_action = onset_action;
  f.started = true;
  f.start_s = 1.0;
  f.manifested = manifested;
  return f;
}

std::string Summary(const EpisodeRecord& r) {
  std::ostringstream out;
  PrintEpisodeSummary(r, out);
  return out.str();
}

TEST(EpisodeSummary, ManifestedFaultWithAFailedActionIsConsequential) {
  EpisodeRecord r = TwoActions();
  r.faults = {Fault(0, true)};
  FillConsequences(&r);
  EXPECT_THAT(Summary(r), HasSubstr("started at 1.00 s, manifested, consequential (pick-up(red_box) failed)"));
}

TEST(EpisodeSummary, ManifestedFaultWithoutAFailedActionIsLatent) {
  EpisodeRecord r = TwoActions();
  r.actions[1].truth = "success";
  r.faults = {Fault(0, true)};
  FillConsequences(&r);
  const std::string text = Summary(r);
  EXPECT_THAT(text, HasSubstr(", manifested, latent (no action failed)"));
  EXPECT_THAT(text, Not(HasSubstr("consequential")));
}

TEST(EpisodeSummary, UnmanifestedFaultIsNeitherButAFailureIsNamed) {
  EpisodeRecord r = TwoActions();
  r.faults = {Fault(0, false)};
  FillConsequences(&r);
  const std::string text = Summary(r);
  EXPECT_THAT(text, HasSubstr(", not manifested (pick-up(red_box) failed all the same)"));
  EXPECT_THAT(text, Not(HasSubstr("latent")));
  r.actions[1].truth = "success";
  FillConsequences(&r);
  EXPECT_THAT(Summary(r), HasSubstr(", not manifested\n"));
}

}  // namespace
}  // namespace faultline::record

namespace faultline::record {
namespace {

// Two episodes' profiles add stage by stage; the table gives per-episode and per-tick
// figures, shares of the episode's wall time and the time no stage covers as "other".
TEST(ProfileTable, AddsStagesAndShowsSharesPerEpisodeAndTick) {
  EpisodeProfile total;
  AddProfile(EpisodeProfile{1.0, 0.8, {{"render", 0.25, 0.2, 10}, {"perception", 0.5, 0.5, 10}}}, &total);
  AddProfile(EpisodeProfile{3.0, 2.0, {{"render", 0.75, 0.6, 30}, {"physics", 1.0, 1.0, 300}}}, &total);
  ASSERT_EQ(total.stages.size(), 3u);
  EXPECT_EQ(total.stages[0], (ProfileStage{"render", 1.0, 0.8, 40}));
  EXPECT_EQ(total.stages[2].stage, "physics");
  const std::string table = ProfileTable(total, 2, 40);
  // render: 1.0 s over 2 episodes = 500 ms/episode, over 40 ticks = 25 ms/tick, 25% of 4 s.
  EXPECT_NE(table.find("| render | 500.0 | 25.00 | 25.0% | 400.0 | 20 |"), std::string::npos) << table;
  // other: 4.0 - (1.0 + 0.5 + 1.0) = 1.5 s, 750 ms/episode, 37.5%.
  EXPECT_NE(table.find("| other (the loop's bookkeeping) | 750.0 | 37.50 | 37.5% |"), std::string::npos) << table;
  EXPECT_NE(table.find("| **episode** | 2000.0 | 100.00 | 100.0% | 1400.0 |"), std::string::npos) << table;
}

}  // namespace
}  // namespace faultline::record
