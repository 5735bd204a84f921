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

}  // namespace faultline::isolation
