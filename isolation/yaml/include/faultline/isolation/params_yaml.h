#pragma once
/// @file
/// The versioned YAML parameter file of the isolator (see
/// scenarios/params/default.yaml for the annotated default). Every error names the
/// file, line, column and key.

#include <string>

#include "faultline/isolation/params.h"

namespace faultline::isolation {

/// Throws faultline::yaml::YamlError on any malformed, unknown, missing or
/// impossible entry (a probability outside [0, 1], a CPT that does not sum to 1,
/// an unknown model type, symbol, mode or relation).
IsolatorParams LoadParamsFile(const std::string& path);
IsolatorParams ParseParams(const std::string& text, const std::string& source_name);

/// Writes `params` in the file format ParseParams reads, with `comment` (may be
/// several lines) as a header. Probabilities get 12 significant digits, so every
/// written distribution sums to 1 within kProbabilitySumTolerance and
/// ParseParams(WriteParams(p)) equals p to 1e-12.
std::string WriteParams(const IsolatorParams& params, const std::string& comment);

}  // namespace faultline::isolation
