// `faultline run SCENARIO.yaml [--seed N] [--params P.yaml] [--control MODE] [--out FILE]
// [--frames DIR] [--trace FILE]`: one headless episode with perception, the monitor and the isolator in
// the loop (testbed/scenario_runs.h). The record (one JSON line) goes to FILE or stdout; a
// summary for people to stderr (record/summary.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "control_option.h"
#include "faultline/common/files.h"
#include "faultline/record/summary.h"
#include "faultline/testbed/scenario_runs.h"

namespace faultline::cli {

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<testbed::ScenarioRunOptions>();
  auto out_path = std::make_shared<std::string>();
  CLI::App* run = app.add_subcommand("run", "Run one episode of a scenario headless and print its JSON record");
  run->add_option("scenario", options->scenario_path, "Scenario YAML file")->required();
  run->add_option("--seed", options->seed, "Episode seed (default: the scenario's seed)");
  run->add_option("--params", options->params_path, "Isolator parameter file (default: the bundled one)")
      ->check(CLI::ExistingFile);
  AddControlOption(run, &options->control, "the scenario's `control`");
  run->add_option("--out", *out_path, "Write the JSON line to this file instead of stdout");
  run->add_option("--frames", options->episode.frames_dir,
                  "Write per tick RGB PNG, depth PNG (mm), segmented PCD and predicates JSON here");
  run->add_option("--trace", options->episode.trace_path,
                  "Write the isolator's inputs as a plan trace (replay it with `faultline isolate`)");
  run->callback([options, out_path] {
    const record::EpisodeRecord record = testbed::RunScenarioFile(*options);
    record::PrintEpisodeSummary(record, std::cerr);
    const std::string line = record::ToJson(record).dump() + "\n";
    if (out_path->empty()) {
      std::cout << line << std::flush;
    } else {
      common::WriteFileAtomic(*out_path, line);
    }
  });
}

}  // namespace faultline::cli
