#include "run_command.h"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "commands.h"
#include "episode_loop.h"
#include "faultline/isolation/params_yaml.h"
#include "scenario_loader.h"

namespace faultline::tools {

std::string DefaultParamsPath() { return std::string(FAULTLINE_SOURCE_DIR) + "/scenarios/params/default.yaml"; }

void PrintEpisodeSummary(const nlohmann::json& r, std::ostream& out) {
  const double wall = r.at("wall_time_s").get<double>();
  const double sim = r.at("sim_time_s").get<double>();
  out << fmt::format("{} (seed {}): {} after {:.2f} s simulated in {:.2f} s wall ({:.1f}x real time, {} ticks)\n",
                     r.at("scenario").get<std::string>(), r.at("seed").get<std::uint64_t>(),
                     r.at("status").get<std::string>(), sim, wall, wall > 0.0 ? sim / wall : 0.0,
                     r.at("ticks").get<int>());
  out << fmt::format("  {:<28} {:<12} {:<12} {:>17}\n", "action", "monitor", "truth", "time [s]");
  for (const auto& a : r.at("actions")) {
    const std::string times = a.contains("start_s") ? fmt::format("{:7.2f} .. {:7.2f}", a.at("start_s").get<double>(),
                                                                  a.at("end_s").get<double>())
                                                    : std::string();
    out << fmt::format("  {:<28} {:<12} {:<12} {:>17}  {}\n", a.at("action").get<std::string>(),
                       a.at("status").get<std::string>(), a.at("truth").get<std::string>(), times,
                       a.value("reason", std::string()));
  }
  if (!r.at("invalid_reason").get<std::string>().empty()) {
    out << "  invalid: " << r.at("invalid_reason").get<std::string>() << "\n";
  }
  const auto& d = r.at("detection");
  if (d.is_null()) {
    out << "  no failure detected\n";
  } else {
    out << fmt::format("  failure detected at {:.2f} s in {}: {}\n", d.at("time_s").get<double>(),
                       d.at("action").get<std::string>(), d.at("reason").get<std::string>());
    const auto& iso = r.at("isolation");
    const double threshold = iso.at("threshold").get<double>();
    for (const char* mode : {"exact", "paper", "flat", "relation_only"}) {
      std::string line;
      int shown = 0;
      for (const auto& c : iso.at(mode)) {
        const double p = c.at("probability").get<double>();
        if (shown == 3 || p <= 0.0) break;
        line += fmt::format("{}{} {:.3f}{}", shown ? ", " : "", c.at("model").get<std::string>(), p,
                            p >= threshold ? " *" : "");
        ++shown;
      }
      out << fmt::format("  candidates ({:<13}) {}\n", mode, line.empty() ? "none" : line);
    }
  }
  if (r.at("faults").empty()) {
    out << "  injected: none\n";
  } else {
    for (const auto& f : r.at("faults")) {
      out << fmt::format("  injected: {}({}) {} intensity {:g}, onset action {} + {:.2f} s{}{}\n",
                         f.at("type").get<std::string>(), f.at("target").get<std::string>(),
                         f.at("mode").get<std::string>(), f.at("intensity").get<double>(),
                         f.at("onset_action").get<int>(), f.at("onset_time_s").get<double>(),
                         f.at("started").get<bool>() ? fmt::format(", started at {:.2f} s", f.at("start_s").get<double>())
                                                     : ", never started",
                         f.at("manifested").get<bool>() ? ", manifested" : ", not manifested");
    }
  }
}

nlohmann::json RunScenario(const RunOptions& options, std::ostream& summary) {
  const sim::Scenario scenario = LoadScenario(options.scenario_path);
  EpisodeRunner runner(isolation::LoadParamsFile(options.params_path.empty() ? DefaultParamsPath() : options.params_path));
  EpisodeOptions episode_options;
  episode_options.frames_dir = options.frames_dir;
  episode_options.trace_path = options.trace_path;
  const nlohmann::json record = runner.Run(scenario, options.seed.value_or(scenario.seed), 0, episode_options);
  PrintEpisodeSummary(record, summary);
  return record;
}

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one episode of a scenario headless and print its JSON record");
  run->add_option("scenario", options->scenario_path, "Scenario YAML file")->required();
  run->add_option("--seed", options->seed, "Episode seed (default: the scenario's seed)");
  run->add_option("--params", options->params_path, "Isolator parameter file (default: the bundled one)")
      ->check(CLI::ExistingFile);
  run->add_option("--out", options->out_path, "Write the JSON line to this file instead of stdout");
  run->add_option("--frames", options->frames_dir,
                  "Write per tick RGB PNG, depth PNG (mm), segmented PCD and predicates JSON here");
  run->add_option("--trace", options->trace_path,
                  "Write the isolator's inputs as a plan trace (replay it with `faultline isolate`)");
  run->callback([options] {
    const nlohmann::json record = RunScenario(*options, std::cerr);
    const std::string line = record.dump() + "\n";
    if (options->out_path.empty()) {
      std::cout << line << std::flush;
      return;
    }
    const std::string tmp = options->out_path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      out << line;
      out.flush();
      if (!out) throw InputError(options->out_path + ": cannot write the episode record");
    }
    std::rename(tmp.c_str(), options->out_path.c_str());
  });
}

}  // namespace faultline::tools
