#pragma once
// Private to scoring: report.html, the browsable page beside report.md (scoring/report.h),
// and the number formats both share. The page shows what WriteReport scored (its
// IsolatorScores and sentences), never a second computation of a metric.

#include <string>
#include <utility>
#include <vector>

#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"
#include "faultline/scoring/report.h"
#include "faultline/scoring/scoring.h"

namespace faultline::scoring::internal {

/// v with `digits` decimals; "n/a" when not finite (the report's number format).
std::string Fixed(double v, int digits = 3);

/// "0.750 (3/4)", or "n/a" for an empty denominator (the report's rate format).
std::string Rate(int numerator, int denominator);

/// "0.045 [0.031, 0.067]": the ECE of an isolator's calibrated probabilities and its bootstrap
/// interval (IsolatorScore::ece_95); "n/a" without pairs.
std::string EceCell(const IsolatorScore& s);

/// Misclassified episodes that get a belief timeline at most (the report's time and size
/// stay bounded on large campaigns; the page says when the bound cut some off).
inline constexpr int kMaxTimelines = 40;

/// Size of a timeline figure in the report [px].
inline constexpr int kTimelineWidth = 960, kTimelineHeight = 260;

/// What the page shows, all computed by WriteReport.
struct HtmlReportInput {
  std::string run_name;      ///< the campaign folder's name
  std::string campaign_dir;  ///< absolute, for the replay commands
  const ReportSummary* summary = nullptr;            ///< headline numbers (files not yet complete)
  const std::vector<IsolatorScore>* scores = nullptr;
  const std::vector<ScoredEpisode>* episodes = nullptr;
  std::vector<const record::EpisodeRecord*> records;  ///< aligned with *episodes
  /// report.md's verdict paragraphs (the best isolator, the learned baseline), in its Markdown.
  std::vector<std::string> verdict;
  /// The parameters to re-isolate with for the timelines; null: no timelines (the page says
  /// how to get them).
  const isolation::IsolatorParams* params = nullptr;
};

/// A figure the page refers to, to be written beside it (path relative to the page).
struct HtmlFigure {
  std::string path;  ///< "timelines/episode_<K>.png"
  std::vector<unsigned char> png;
};

/// The page, and into `figures` the timeline PNGs it links to.
std::string ReportHtml(const HtmlReportInput& input, std::vector<HtmlFigure>* figures);

}  // namespace faultline::scoring::internal
