#pragma once
/// @file
/// Registers `faultline campaign` (campaign_runner.h) and `faultline merge`
/// (merge.h). Exit codes: 0 when every episode of the shard is recorded (crashed and
/// timeout episodes are results, not errors); 1 bad input (campaign, scenario,
/// parameters, URDF, an output directory of another campaign, an incomplete merge);
/// 2 bad arguments; 3 internal error; on SIGINT/SIGTERM the program ends by that
/// signal (shell status 130/143) after keeping every complete record.

#include <CLI/CLI.hpp>

namespace faultline::tools {

void AddCampaignCommands(CLI::App& app);

}  // namespace faultline::tools
