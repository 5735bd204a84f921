// Belief timelines of recorded episodes (scoring/timeline.h): the beliefs are the ones
// re-isolation gives, they are probabilities, and the plot decodes to its size, drawn whole
// or in part. The records are six episodes of a default campaign (transport and
// blocks-tower; right, misclassified, undetected and a false alarm) re-isolated with the
// parameters beside them: tests/data/records/def_look2_sample.jsonl and .params.yaml.
#include "faultline/scoring/timeline.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/scoring/reisolation.h"
#include "test_paths.h"

namespace faultline::scoring {
namespace {

using ::testing::HasSubstr;

std::vector<record::EpisodeRecord> Sample() {
  return record::ReadRecordsFile(faultline::testing::SourcePath("tests/data/records/def_look2_sample.jsonl"));
}

isolation::IsolatorParams Default() {
  return isolation::LoadParamsFile(faultline::testing::SourcePath("tests/data/records/def_look2_sample.params.yaml"));
}

double ExactProbability(const record::Isolation& isolation, bool at_detection, const std::string& model) {
  const auto& lists = at_detection ? isolation.at_detection : isolation.isolators;
  for (const record::Candidate& c : lists.at("exact")) {
    if (c.model == model) return c.probability;
  }
  return 0.0;
}

// Index into times_s of the detecting action's last tick.
std::size_t DetectionTick(const record::EpisodeRecord& r) {
  std::size_t ticks = 0;
  for (const record::ActionFeatures& f : r.features) {
    ticks += f.times_s.size();
    if (f.action_index == r.detection->action_index) return ticks - 1;
  }
  ADD_FAILURE() << "no features of the detecting action";
  return 0;
}

// Both sides run the same code (one replay path) on the same doubles: equal, not close.
TEST(Timeline, AtTheDetectionAndAtTheEndItIsWhatReisolationGives) {
  const isolation::IsolatorParams params = Default();
  int detected = 0, with_look = 0;
  for (const record::EpisodeRecord& r : Sample()) {
    if (!r.detection) continue;
    ++detected;
    const BeliefTimeline t = TimelineFromRecord(r, params, "sample");
    const std::optional<record::Isolation> iso = Reisolate(r, params, "sample");
    ASSERT_TRUE(iso.has_value());
    ASSERT_FALSE(t.series.empty());
    const bool look = !iso->at_detection.empty();
    with_look += look ? 1 : 0;
    for (const TimelineSeries& s : t.series) {
      EXPECT_EQ(s.p_failure.back(), ExactProbability(*iso, false, s.model)) << r.episode << " " << s.model;
      EXPECT_EQ(s.p_failure[DetectionTick(r)], ExactProbability(*iso, look, s.model)) << r.episode << " " << s.model;
    }
  }
  EXPECT_GE(detected, 4);
  EXPECT_GE(with_look, 1);
}

TEST(Timeline, SeriesAreProbabilitiesOrNaNAlignedWithTheTicks) {
  for (const record::EpisodeRecord& r : Sample()) {
    const BeliefTimeline t = TimelineFromRecord(r, Default(), "sample");
    ASSERT_FALSE(t.times_s.empty());
    for (std::size_t i = 1; i < t.times_s.size(); ++i) EXPECT_LE(t.times_s[i - 1], t.times_s[i]);
    for (const TimelineSeries& s : t.series) {
      ASSERT_EQ(s.p_failure.size(), t.times_s.size()) << s.model;
      for (double p : s.p_failure) EXPECT_TRUE(std::isnan(p) || (p >= 0.0 && p <= 1.0)) << s.model << " " << p;
      EXPECT_TRUE(std::isfinite(s.p_failure.back())) << s.model;
    }
  }
}

// Episode 1 (transport): move-to-obj relates Vision, ExternalEvent and Localization, not the
// gripper, which first gets a node at pick-up.
TEST(Timeline, AModelHasNoBeliefBeforeItsFirstRelatedStep) {
  const std::vector<record::EpisodeRecord> sample = Sample();
  const record::EpisodeRecord& r = sample.front();
  ASSERT_EQ(r.episode, 1);
  const BeliefTimeline t = TimelineFromRecord(r, Default(), "sample");
  const std::size_t first_step = r.features.front().times_s.size();
  for (const TimelineSeries& s : t.series) {
    const bool related = r.features.front().models.count(s.model) > 0;
    EXPECT_EQ(std::isnan(s.p_failure.front()), !related) << s.model;
    EXPECT_TRUE(std::isfinite(s.p_failure[first_step])) << s.model;  // every model is related to pick-up
  }
}

TEST(Timeline, MarksComeFromTheRecord) {
  const std::vector<record::EpisodeRecord> sample = Sample();
  const record::EpisodeRecord& r = sample.front();
  const BeliefTimeline t = TimelineFromRecord(r, Default(), "sample");
  ASSERT_EQ(t.fault_onsets.size(), 1u);
  EXPECT_EQ(t.fault_onsets[0].time_s, r.faults[0].start_s);
  EXPECT_EQ(t.fault_onsets[0].label, "localization/bias");
  ASSERT_TRUE(t.detection && t.isolation);
  EXPECT_EQ(t.detection->time_s, r.detection->time_s);
  EXPECT_EQ(t.detection->label, "detected: pose");
  EXPECT_EQ(t.isolation->label, "isolated: localization");  // the record's exact list names it at 1.000
  EXPECT_EQ(t.isolation->time_s, r.features.back().times_s.back());  // the end of the look
  EXPECT_EQ(t.threshold, Default().threshold);
  ASSERT_FALSE(t.actions.empty());
  EXPECT_EQ(t.actions.front().name, "move-to-obj(red_box)");
  EXPECT_EQ(t.actions.back().name, "observe(red_box)");
}

TEST(Timeline, AnUndetectedEpisodeHasNoDetectionOrIsolationMark) {
  for (const record::EpisodeRecord& r : Sample()) {
    if (r.detection) continue;
    const BeliefTimeline t = TimelineFromRecord(r, Default(), "sample");
    EXPECT_FALSE(t.detection.has_value());
    EXPECT_FALSE(t.isolation.has_value());
    EXPECT_FALSE(t.series.empty());
    return;
  }
  FAIL() << "the sample has no undetected episode";
}

TEST(Timeline, ARecordWithoutFeaturesIsAnErrorNamingIt) {
  record::EpisodeRecord r = Sample().front();
  r.features.clear();
  try {
    TimelineFromRecord(r, Default(), "runs/x/episodes.jsonl:7");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("runs/x/episodes.jsonl:7"));
    EXPECT_THAT(e.what(), HasSubstr("no features"));
  }
}

TEST(Timeline, PngDecodesToTheRequestedSize) {
  const BeliefTimeline t = TimelineFromRecord(Sample().front(), Default(), "sample");
  const std::vector<unsigned char> png = TimelinePng(t, 960, 260);
  const cv::Mat image = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 960);
  EXPECT_EQ(image.rows, 260);
}

// The video's use: the timeline so far, the cursor at its last tick. Drawing must not read
// past the partial series, and what lies after the cursor is not drawn.
TEST(Timeline, DrawsAPartialTimelineAndOnlyWhatLiesBeforeTheCursor) {
  const BeliefTimeline full = TimelineFromRecord(Sample().front(), Default(), "sample");
  BeliefTimeline partial = full;
  const std::size_t k = full.times_s.size() / 2;
  partial.times_s.resize(k);
  for (TimelineSeries& s : partial.series) s.p_failure.resize(k);
  const int w = 960, h = 200;
  std::vector<std::uint8_t> a(w * h * 3), b(w * h * 3), c(w * h * 3, 7);
  DrawTimeline(partial, partial.times_s.back(), w, h, a.data());
  DrawTimeline(full, partial.times_s.back(), w, h, b.data());
  DrawTimeline(full, std::numeric_limits<double>::quiet_NaN(), w, h, c.data());
  EXPECT_EQ(a, b);  // the whole timeline cut at the cursor is the timeline so far
  EXPECT_NE(b, c);  // the rest is drawn without a cursor
}

TEST(Timeline, RefusesAnImageTooSmallForItsAxes) {
  const BeliefTimeline t;
  std::vector<std::uint8_t> buffer(100 * 100 * 3);
  EXPECT_THROW(DrawTimeline(t, 0.0, 100, 100, buffer.data()), std::invalid_argument);
  EXPECT_THROW(TimelinePng(t, 100, 100), std::invalid_argument);
}

TEST(Timeline, AnEmptyTimelineStillDraws) {
  const BeliefTimeline t;
  const cv::Mat image = cv::imdecode(TimelinePng(t, 320, 120), cv::IMREAD_COLOR);
  EXPECT_EQ(image.cols, 320);
}

}  // namespace
}  // namespace faultline::scoring
