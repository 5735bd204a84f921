// `faultline merge DIR... --out DIR2`: joins the shards of a campaign (results/merge.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "output_paths.h"
#include "faultline/results/merge.h"

namespace faultline::cli {

void AddMergeCommand(CLI::App& app) {
  auto merge = std::make_shared<results::MergeOptions>();
  CLI::App* m = app.add_subcommand("merge", "Merge the shards of a campaign; checks every episode is there exactly once");
  m->add_option("dirs", merge->dirs, "Campaign output directories holding the shards")
      ->required()
      ->check(CLI::ExistingDirectory);
  m->add_option("--out", merge->out_dir, "Output directory for episodes.jsonl and the report")
      ->required()
      ->check(OutputDirectory());
  m->callback([merge] { results::Merge(*merge, std::cerr); });
}

}  // namespace faultline::cli
