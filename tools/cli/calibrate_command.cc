// `faultline calibrate EPISODES... --out params.yaml [--base P.yaml] [--pseudocount K]
// [--emissions independent|autoregressive] [--run-bins 1,2,4,...] [--by-action] [--no-forest]`: the isolator's parameters
// estimated from labelled episode records (scoring/calibration_records.h), written with the
// support of every estimate, and the learned baseline trained on the same records
// (learned/forest.h), written beside them as learned::ForestPathFor(out)
// ("params.forest.yml") with its samples per class.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "output_paths.h"
#include "faultline/common/data_paths.h"
#include "faultline/common/files.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/learned/forest.h"
#include "faultline/record/episode_record.h"
#include "faultline/scoring/calibration_records.h"

namespace faultline::cli {

void AddCalibrateCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out_path;
    std::string base_path;
    double pseudocount = 1.0;
    std::string emissions;
    std::vector<int> run_bins;
    bool by_action = false;
    bool no_forest = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Estimate isolator CPTs and rates from labelled episode records");
  cmd->add_option("episodes", opt->inputs, "Campaign folders (episodes*.jsonl) or JSONL files")->required();
  cmd->add_option("--out", opt->out_path, "Parameter file to write (YAML; - for stdout)")
      ->required()
      ->check(OutputFile());
  cmd->add_option("--base", opt->base_path, "Parameters to start from (default: the bundled ones)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--pseudocount", opt->pseudocount, "Additive smoothing per outcome")->check(CLI::NonNegativeNumber);
  cmd->add_option("--emissions", opt->emissions, "Emission model to estimate (default: the base's)")
      ->check(CLI::IsMember({"independent", "autoregressive"}));
  cmd->add_option("--run-bins", opt->run_bins,
                  "Autoregressive emissions: the run-length classes of the next-symbol tables, by lower edge in "
                  "ticks, from 1 (default: the base's)")
      ->delimiter(',')
      ->check(CLI::Range(1, isolation::kMaxRunClassEdge));
  cmd->add_flag("--by-action", opt->by_action, "Estimate each action's own tables too (emissions, detection, onset)");
  cmd->add_flag("--no-forest", opt->no_forest,
                "Do not train the learned baseline (removes a forest file left beside --out)");
  cmd->callback([opt] {
    const std::string base_path = opt->base_path.empty() ? common::DefaultParamsPath() : opt->base_path;
    isolation::IsolatorParams base = isolation::LoadParamsFile(base_path);
    if (!opt->emissions.empty()) {
      base.emissions = opt->emissions == "autoregressive" ? isolation::EmissionModel::kAutoregressive
                                                          : isolation::EmissionModel::kIndependent;
      // Calibrate fills the next-symbol tables autoregressive emissions need; independent
      // ones have none.
      if (base.emissions == isolation::EmissionModel::kIndependent) {
        base.run_bins = {1};
        for (isolation::FailureModelParams& m : base.models) {
          m.next_success.clear();
          m.next_failure.clear();
        }
      }
    }
    if (!opt->run_bins.empty()) {
      if (base.emissions != isolation::EmissionModel::kAutoregressive) {
        throw InputError("calibrate: --run-bins needs autoregressive emissions (--emissions autoregressive)");
      }
      try {
        isolation::ValidateRunBins(opt->run_bins);
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string("calibrate: --run-bins: ") + e.what());
      }
      base.run_bins = opt->run_bins;
    }
    const scoring::CalibrationRun run = scoring::CalibrateFromRecords(opt->inputs, base, opt->pseudocount, opt->by_action);
    common::WriteFileAtomic(opt->out_path, isolation::WriteParams(run.result.params, run.header));
    std::cerr << run.header
              << fmt::format("calibrate: {} episodes, base {} -> {}\n", run.episodes, base_path, opt->out_path);
    if (opt->out_path == "-") {
      std::cerr << "calibrate: parameters on stdout: no forest file written\n";
      return;
    }
    // The forest belongs to the parameter file it sits beside: never leave a stale one.
    const std::string forest_path = learned::ForestPathFor(opt->out_path);
    const auto drop_stale = [&forest_path](const std::string& why) {
      std::error_code ignored;
      const bool removed = std::filesystem::remove(forest_path, ignored);
      std::cerr << "calibrate: no forest (" << why << ")" << (removed ? "; removed the old " + forest_path : "")
                << "\n";
    };
    if (opt->no_forest) return drop_stale("--no-forest");
    std::vector<record::EpisodeRecord> records;
    for (const std::string& file : record::RecordInputFiles(opt->inputs)) {
      std::vector<record::EpisodeRecord> some = record::ReadRecordsFile(file);
      records.insert(records.end(), std::make_move_iterator(some.begin()), std::make_move_iterator(some.end()));
    }
    std::vector<std::string> actions;
    for (const auto& [action, relations] : run.result.params.relations) actions.push_back(action);
    const learned::TrainingRun forest = learned::TrainFromRecords(records, learned::LayoutForActions(actions));
    std::cerr << forest.header;
    if (!forest.forest) return drop_stale("fewer than two fault classes among the examples");
    forest.forest->Save(forest_path, forest.header);
    std::cerr << "calibrate: forest -> " << forest_path << "\n";
  });
}

}  // namespace faultline::cli
