#pragma once
/// @file
/// The one place where campaign results are handed to scoring (scoring::WriteReport):
/// called at the end of a complete unsharded campaign and by `faultline merge`.

#include <ostream>
#include <string>
#include <vector>

#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"

namespace faultline::results {

/// Writes the campaign report into `dir` and prints its summary (scoring::PrintReportSummary)
/// to `log`; with `params` (those the episodes ran with) report.html gets the belief
/// timelines of its misclassified episodes.
void WriteCampaignReport(const std::string& dir, const std::vector<record::EpisodeRecord>& records, std::ostream& log,
                         const isolation::IsolatorParams* params = nullptr);

}  // namespace faultline::results
