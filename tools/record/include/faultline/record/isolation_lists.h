#pragma once
/// @file
/// The isolators' results as an episode record keeps them (record::Isolation): one ranked
/// list of every model per isolator. One definition for the episode loop and for
/// re-isolating recorded episodes.

#include <map>
#include <string>
#include <vector>

#include "faultline/isolation/isolator.h"
#include "faultline/record/episode_record.h"

namespace faultline::record {

/// Every model of `model`, most probable first as `result` ranks them; models never related
/// to an action follow with probability 0 (instance order). Target: the object's name for
/// per-object models, "robot" for the others. Each one's `calibrated` is its probability
/// through `map` (isolation::CalibratedProbabilities over the list; the identity by default:
/// relation_only's 1 / n needs none).
std::vector<Candidate> CandidatesOf(const isolation::IsolatorModel& model, const isolation::IsolationResult& result,
                                    const isolation::ProbabilityMap& map = {});

/// exact, paper, flat and relation_only on `state` now, exact, paper and flat through the
/// params' probability maps.
std::map<std::string, std::vector<Candidate>> IsolateAll(const isolation::IsolatorModel& model,
                                                         const isolation::IsolatorState& state);

}  // namespace faultline::record
