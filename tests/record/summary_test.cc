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
