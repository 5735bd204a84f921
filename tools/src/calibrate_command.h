#pragma once
/// @file
/// `faultline calibrate EPISODES... --out params.yaml [--base P.yaml] [--pseudocount K]`:
/// estimates the isolator's CPTs, priors, transitions and tick hazards from labelled
/// episode records (campaign folders holding episodes*.jsonl, or JSONL files), as the
/// paper derives its observation probabilities from sensor statistics.
///
/// Labels come from the injected ground truth: a model's latent at a tick is
/// *failure* while a fault of its type (and object, for Vision) is active, i.e. started
/// and not yet ended; an action node is failed when any of its ticks is. The symbols
/// are the ones the model saw (the record's `features`). Counts are smoothed by
/// Calibrate (isolation/calibration.h), the no-evidence symbols tied across latents,
/// and the support of every estimate is printed
/// and written into the file's header comment.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "faultline/isolation/calibration.h"

namespace faultline::tools {

/// Adds one episode record's labelled ticks to `counts`. Throws InputError naming
/// `where` for a record without features or with an unknown model name.
void CountEpisode(const nlohmann::json& record, const std::string& where, isolation::CalibrationCounts* counts);

void AddCalibrateCommand(CLI::App& app);

}  // namespace faultline::tools
