// `faultline reisolate RUN --params P.yaml --out DIR`: RUN's episode records with their
// isolation recomputed from their features under P (scoring/reisolation.h; the forest
// beside P too, learned::LoadForestBeside, when there is one), written to
// DIR/episodes.jsonl and scored there (scoring/report.h). No simulation: an A/B of
// isolator parameters on the same episodes in seconds.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.h"
#include "output_paths.h"
#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/learned/forest.h"
#include "faultline/scoring/reisolation.h"
#include "faultline/scoring/report.h"

namespace faultline::cli {

void AddReisolateCommand(CLI::App& app) {
  struct Options {
    std::string run;
    std::string params_path;
    std::string out_dir;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "reisolate", "Recompute a campaign's isolation from its records' features under other parameters, and score it");
  cmd->add_option("RUN", opt->run, "campaign directory holding episodes.jsonl")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--params", opt->params_path, "isolator parameters (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out_dir, "directory for the re-isolated episodes.jsonl and the report")
      ->required()
      ->check(OutputDirectory());
  cmd->callback([opt] {
    namespace fs = std::filesystem;
    if (fs::exists(opt->out_dir) && fs::equivalent(opt->run, opt->out_dir)) {
      throw InputError(opt->out_dir + ": is RUN itself; re-isolated records go to another directory");
    }
    const isolation::IsolatorParams params = isolation::LoadParamsFile(opt->params_path);
    const std::optional<learned::Forest> forest = learned::LoadForestBeside(opt->params_path);
    const std::string in = (fs::path(opt->run) / "episodes.jsonl").string();
    std::vector<int> lines;
    const std::vector<record::EpisodeRecord> records = record::ReadRecordsFile(in, &lines);
    std::string text;
    int changed = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
      record::EpisodeRecord r = records[i];
      if (r.scored()) {
        r.isolation = scoring::Reisolate(r, params, fmt::format("{}:{}", in, lines[i]));
        if (forest) learned::AddForestIsolation(*forest, &r);
        changed += r.isolation != records[i].isolation ? 1 : 0;
      }
      text += record::ToJson(r).dump() + "\n";
    }
    fs::create_directories(opt->out_dir);
    common::WriteFileAtomic((fs::path(opt->out_dir) / "episodes.jsonl").string(), text);
    std::cerr << fmt::format("reisolate: {} records of {} under {}; the isolation of {} changed\n", records.size(), in,
                             opt->params_path, changed);
    scoring::PrintReportSummary(scoring::ReportDirectory(opt->out_dir, "", opt->params_path), std::cout);
  });
}

}  // namespace faultline::cli
