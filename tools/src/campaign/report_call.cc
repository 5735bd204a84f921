#include "campaign/report_call.h"

#include <cmath>

#include <fmt/format.h>

#include "report/report.h"

namespace faultline::tools::campaign {

void WriteCampaignReport(const std::string& dir, const std::vector<nlohmann::json>& records, std::ostream& log) {
  const ReportSummary s = WriteReport(dir, records);
  std::string line = fmt::format("report: {} records, {} scored, {} excluded", s.records, s.scored, s.excluded);
  if (const auto it = s.isolators.find(s.best_isolator); it != s.isolators.end()) {
    line += fmt::format("; best isolator {} (accuracy {:.3f}, macro-F1 {:.3f})", s.best_isolator,
                        it->second.accuracy, it->second.macro_f1);
  }
  log << line << "; written to " << dir << "\n";
}

}  // namespace faultline::tools::campaign
