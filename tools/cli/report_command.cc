// `faultline report DIR [--compare OTHER]`: scores DIR/episodes.jsonl into DIR, and with
// --compare also re-scores OTHER/episodes.jsonl for the gap between the runs
// (scoring/report.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "faultline/scoring/report.h"

namespace faultline::cli {

void AddReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Score a campaign: confusion matrices, metrics.json, report.md in DIR");
  auto dir = std::make_shared<std::string>();
  auto compare = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "campaign directory holding episodes.jsonl")->required();
  cmd->add_option("--compare", *compare,
                  "another campaign directory (e.g. the hold-out run): re-score its episodes.jsonl and add both "
                  "runs' headline figures and their gap with 95% intervals to DIR's report (OTHER is only read)");
  cmd->callback([dir, compare] { scoring::PrintReportSummary(scoring::ReportDirectory(*dir, *compare), std::cout); });
}

}  // namespace faultline::cli
