// `faultline report DIR [--forest FILE]`: scores DIR/episodes.jsonl into DIR
// (scoring/report.h); --forest re-scores the records' `forest` lists with FILE first
// (learned::AddForestIsolation), e.g. to measure a forest on records made without one.
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "faultline/learned/forest.h"
#include "faultline/scoring/report.h"

namespace faultline::cli {

void AddReportCommand(CLI::App& app) {
  struct Options {
    std::string dir;
    std::string forest_path;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("report", "Score a campaign: confusion matrices, metrics.json, report.md in DIR");
  cmd->add_option("DIR", opt->dir, "campaign directory holding episodes.jsonl")->required();
  cmd->add_option("--forest", opt->forest_path,
                  "Re-score every detected episode's `forest` lists with this forest file (written by calibrate)");
  cmd->callback([opt] {
    std::function<void(record::EpisodeRecord*)> amend;
    std::optional<learned::Forest> forest;
    if (!opt->forest_path.empty()) {
      forest = learned::Forest::Load(opt->forest_path);
      amend = [&forest](record::EpisodeRecord* r) { learned::AddForestIsolation(*forest, r); };
    }
    scoring::PrintReportSummary(scoring::ReportDirectory(opt->dir, amend), std::cout);
  });
}

}  // namespace faultline::cli
