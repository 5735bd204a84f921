// `faultline report DIR`: scores DIR/episodes.jsonl into DIR (scoring/report.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "faultline/scoring/report.h"

namespace faultline::cli {

void AddReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Score a campaign: confusion matrices, metrics.json, report.md in DIR");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "campaign directory holding episodes.jsonl")->required();
  cmd->callback([dir] { scoring::PrintReportSummary(scoring::ReportDirectory(*dir), std::cout); });
}

}  // namespace faultline::cli
