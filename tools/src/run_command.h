#pragma once
/// @file
/// `faultline run SCENARIO.yaml [--seed N] [--out FILE]`: one headless episode,
/// written as one JSON line (DESIGN.md section 7) to FILE or stdout; a summary
/// for people goes to stderr.
///
/// JSON fields: scenario, source, episode (0), seed, status (succeeded | failed |
/// invalid), invalid_reason, faults ([] until fault injection exists), actions
/// [{action, status, start_s, end_s, reason}], objects [{name, p_W [x, y, z],
/// q_WO [w, x, y, z]}] (final ground-truth poses), sim_time_s, wall_time_s, version.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "faultline/sim/episode.h"

namespace faultline::tools {

struct RunOptions {
  std::string scenario_path;
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  std::string out_path;               ///< empty: stdout
};

/// The episode's JSON record. Every field but wall_time_s is a function of the
/// scenario, the seed and the build.
nlohmann::json EpisodeJson(const sim::Scenario& scenario, std::uint64_t seed, const sim::EpisodeResult& result,
                           double wall_time_s);

/// Loads the scenario and robot, runs the episode, returns its record and prints
/// the summary to `summary`. Throws on bad input (YamlError, robots::UrdfError).
nlohmann::json RunScenario(const RunOptions& options, std::ostream& summary);

void AddRunCommand(CLI::App& app);

}  // namespace faultline::tools
