#include "faultline/results/campaign_report.h"

#include "faultline/scoring/report.h"

namespace faultline::results {

void WriteCampaignReport(const std::string& dir, const std::vector<record::EpisodeRecord>& records, std::ostream& log) {
  scoring::PrintReportSummary(scoring::WriteReport(dir, records), log);
}

}  // namespace faultline::results
