#pragma once
/// @file
/// Paths for tests: the source tree (data files) and the build tree (programs).

#include <string>

namespace faultline::testing {

/// Absolute path of `relative` under the repository root, e.g. "scenarios/params/default.yaml".
std::string SourcePath(const std::string& relative);
/// Absolute path of `relative` under the top build directory, e.g. "tools/faultline".
std::string BinaryPath(const std::string& relative);
/// A fresh, empty directory for one test (removed by the test's TearDown or left for debugging).
std::string MakeTempDir(const std::string& tag);

}  // namespace faultline::testing
