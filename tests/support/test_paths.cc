#include "test_paths.h"

#include <filesystem>
#include <random>

namespace faultline::testing {

std::string SourcePath(const std::string& relative) {
  return (std::filesystem::path(FAULTLINE_SOURCE_DIR) / relative).string();
}

std::string BinaryPath(const std::string& relative) {
  return (std::filesystem::path(FAULTLINE_BINARY_DIR) / relative).string();
}

std::string MakeTempDir(const std::string& tag) {
  // Unique per process and call; tests may run in parallel under ctest -j.
  static std::mt19937_64 rng(std::random_device{}());
  const auto dir = std::filesystem::temp_directory_path() /
                   ("faultline-" + tag + "-" + std::to_string(rng()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace faultline::testing
