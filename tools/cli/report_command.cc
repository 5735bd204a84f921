// `faultline report DIR [--compare OTHER] [--params P.yaml]`: scores DIR/episodes.jsonl into
// DIR (report.md, report.html, ...), with --compare also re-scores OTHER/episodes.jsonl for
// the gap between the runs, and with --params draws the misclassified episodes' belief
// timelines (scoring/report.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "faultline/scoring/report.h"

namespace faultline::cli {

void AddReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Score a campaign: confusion matrices, metrics.json, report.md and report.html in DIR");
  auto dir = std::make_shared<std::string>();
  auto compare = std::make_shared<std::string>();
  auto params = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "campaign directory holding episodes.jsonl")->required();
  cmd->add_option("--compare", *compare,
                  "another campaign directory (e.g. the hold-out run): re-score its episodes.jsonl and add both "
                  "runs' headline figures and their gap with 95% intervals to DIR's report (OTHER is only read)");
  cmd->add_option("--params", *params,
                  "the isolator parameters (YAML) the campaign ran with: report.html then shows the belief timeline of "
                  "each misclassified episode")
      ->check(CLI::ExistingFile);
  cmd->callback([dir, compare, params] {
    scoring::PrintReportSummary(scoring::ReportDirectory(*dir, *compare, *params), std::cout);
  });
}

}  // namespace faultline::cli
