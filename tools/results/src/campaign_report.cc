#include "faultline/results/campaign_report.h"

#include "faultline/scoring/report.h"

namespace faultline::results {

void WriteCampaignReport(const std::string& dir, const std::vector<record::EpisodeRecord>& records, std::ostream& log,
                         const isolation::IsolatorParams* params) {
  scoring::PrintReportSummary(scoring::WriteReport(dir, records, {}, nullptr, params), log);
}

}  // namespace faultline::results
