#pragma once
/// @file
/// Re-isolating recorded episodes under other parameters. A record's `features` hold every
/// tick's symbol of every model related to the running step, up to the detection and
/// through the diagnostic look; isolation never steers the robot, so feeding them to the
/// isolators (isolation::UpdateSymbols) reproduces what the episode loop would have
/// isolated had it run with those parameters, without simulating again. With the
/// parameters an episode ran with it reproduces its record's isolation exactly (tested on
/// recorded campaigns): an A/B of isolators on the very same episodes.

#include <optional>
#include <string>

#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"

namespace faultline::scoring {

/// The isolation `params` give on `record`'s features: the isolators after the detecting
/// action and, when the record has the diagnostic look's step, after it (the former
/// becoming at_detection). nullopt for a record without a detection. The step of plan
/// action k is that action (its arguments: the object names in its text, other arguments
/// are not objects); the look's step is `observe` of the object its Vision model names.
/// The detection's check, and the object it named, are observed after the detecting action
/// (isolation::ObserveDetection).
/// Throws InputError naming `where` when the features do not fit: a step's models are not
/// the ones the params' relation table relates, a symbol is outside its model's alphabet,
/// a step names an action the table lacks, or the detecting action has no step.
std::optional<record::Isolation> Reisolate(const record::EpisodeRecord& record, const isolation::IsolatorParams& params,
                                           const std::string& where);

}  // namespace faultline::scoring
