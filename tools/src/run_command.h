#pragma once
/// @file
/// `faultline run SCENARIO.yaml [--seed N] [--params P.yaml] [--out FILE] [--frames DIR]
/// [--trace FILE]`:
/// one headless episode with perception, the monitor and the isolator in the loop
/// (tools/src/episode_loop.h), written as one JSON line (the record schema is in
/// episode_loop.h) to FILE or stdout; a summary for people goes to stderr: the action
/// trace with the monitor's verdict beside the ground truth, the detected failure, the
/// ranked candidate causes and the injected faults.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace faultline::tools {

struct RunOptions {
  std::string scenario_path;
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  std::string params_path;            ///< isolator parameters; empty: the bundled default
  std::string out_path;               ///< empty: stdout
  std::string frames_dir;             ///< empty: no per-tick debug output
  std::string trace_path;             ///< empty: no isolator-input trace
};

/// The bundled default isolator parameters (scenarios/params/default.yaml in the source tree).
std::string DefaultParamsPath();

/// Loads the scenario, robot and parameters, runs the episode, returns its record and
/// prints the summary to `summary`. Throws on bad input (YamlError, robots::UrdfError).
nlohmann::json RunScenario(const RunOptions& options, std::ostream& summary);

/// The human-readable summary of an episode record.
void PrintEpisodeSummary(const nlohmann::json& record, std::ostream& out);

void AddRunCommand(CLI::App& app);

}  // namespace faultline::tools
