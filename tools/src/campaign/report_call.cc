#include "campaign/report_call.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "report/report.h"

namespace faultline::tools::campaign {

void WriteCampaignReport(const std::string& dir, const std::vector<nlohmann::json>& records, std::ostream& log) {
  const ReportSummary s = WriteReport(dir, records);
  log << fmt::format("report: {} records, {} scored, {} excluded (crashed, timeout, invalid), {} fault-free\n",
                     s.records, s.scored, s.excluded, s.fault_free);
  for (const auto& [name, i] : s.isolators) {
    log << fmt::format("  {:<14} single-fault accuracy {:5.1f}%  macro-F1 {:.3f}  top-2 {:5.1f}%  Brier {:.3f}\n", name,
                       100.0 * i.single_fault_accuracy, i.macro_f1, 100.0 * i.top2_accuracy, i.brier);
  }
  if (const auto it = s.isolators.find(s.best_isolator); it != s.isolators.end()) {
    // A rate over no episodes (no fault-free class in the campaign) is NaN: say so in words.
    auto percent = [](double rate) { return std::isnan(rate) ? std::string("n/a") : fmt::format("{:.1f}%", 100.0 * rate); };
    log << fmt::format("  detection rate {}, false alarms on {} of fault-free episodes; best: {}\n",
                       percent(it->second.detection_rate), percent(it->second.false_alarm_rate), s.best_isolator);
  }
  log << "report: " << (s.files.empty() ? dir : s.files.back()) << "\n";
}

}  // namespace faultline::tools::campaign
