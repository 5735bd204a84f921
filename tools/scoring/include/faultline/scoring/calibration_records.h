#pragma once
/// @file
/// Calibration from labelled episode records (what `faultline calibrate` runs): the
/// isolator's CPTs, priors, transitions, tick hazards and evidence weights estimated from
/// the symbols each model saw against the injected truth, as the paper derives its
/// observation probabilities from sensor statistics.
///
/// Labels come from the injected ground truth: a model's latent at a tick is *failure*
/// while a fault of its type (and object, for Vision) is active, i.e. started and not yet
/// ended; an action node is failed when any of its ticks is. The symbols are the ones the
/// model saw (the record's `features`). Counts are smoothed by isolation::Calibrate, the
/// no-evidence symbols tied across latents, and the support of every estimate is written
/// into the parameter file's header comment.

#include <string>
#include <vector>

#include "faultline/isolation/calibration.h"
#include "faultline/record/episode_record.h"

namespace faultline::scoring {

/// Adds one scored episode record's labelled ticks to `counts`. Throws InputError naming
/// `where` for an unknown model name or a symbol outside the model's alphabet.
void CountEpisode(const record::EpisodeRecord& record, const std::string& where,
                  isolation::CalibrationCounts* counts);

struct CalibrationRun {
  int episodes = 0;  ///< scored records counted (invalid, crashed, timeout are skipped)
  isolation::CalibrationResult result;
  std::string header;  ///< the parameter file's header comment: sources and support
};

/// Reads every record of `inputs` (campaign folders holding episodes*.jsonl, or JSONL
/// files), counts them and calibrates from `base`. Throws InputError for a missing input,
/// a malformed record, or no usable record. `by_action`: per-action tables (emissions,
/// detection, onset: isolation::Calibrate). Then the probability maps of exact, paper and flat
/// (isolation::FitProbabilityMap), fitted on the same records re-isolated with the new
/// tables (Reisolate), pairs as the report's calibration counts them: every candidate of a
/// detected episode, labelled by whether its model is a manifested fault's; paper's and flat's
/// scores conditioned on some model having failed (ProbabilityMap::conditioned). A map the data
/// cannot fix stays the identity; the header says which. The records are taken in episode
/// order, so the result does not depend on the order they were written in.
CalibrationRun CalibrateFromRecords(const std::vector<std::string>& inputs, const isolation::IsolatorParams& base,
                                    double pseudocount, bool by_action = false);

}  // namespace faultline::scoring
