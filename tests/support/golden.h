#pragma once
/// @file
/// Golden files: one comparison and one update rule for every suite. A golden changes only
/// on purpose: run the suite with FAULTLINE_UPDATE_GOLDEN=1, which rewrites every golden
/// the run compares (the test then passes, saying so), and give the reason in the commit.

#include <string>

#include <nlohmann/json.hpp>

namespace faultline::testing {

/// The golden JSON file at `relative` under the source tree, for a comparison of the
/// caller's own (e.g. with a tolerance). Under FAULTLINE_UPDATE_GOLDEN=1 first writes `got`
/// there (pretty-printed, indent `indent`). Fails the test (ADD_FAILURE) and returns null
/// when the file is missing.
nlohmann::json GoldenFor(const nlohmann::json& got, const std::string& relative, int indent = 2);

/// EXPECTs that `got` equals the JSON golden file at `relative` under the source tree;
/// `context` is printed on a mismatch (e.g. the full record). Updates as GoldenFor.
void ExpectMatchesGolden(const nlohmann::json& got, const std::string& relative, const std::string& context = "",
                         int indent = 2);

}  // namespace faultline::testing
