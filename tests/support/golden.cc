#include "golden.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>

#include "test_paths.h"

namespace faultline::testing {

nlohmann::json GoldenFor(const nlohmann::json& got, const std::string& relative, int indent) {
  const std::string path = SourcePath(relative);
  const char* update = std::getenv("FAULTLINE_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << got.dump(indent) << "\n";
    std::cout << "[ golden   ] rewrote " << path << "\n";
  }
  std::ifstream in(path);
  if (!in) {
    ADD_FAILURE() << path << " missing; run with FAULTLINE_UPDATE_GOLDEN=1 to write it";
    return nullptr;
  }
  return nlohmann::json::parse(in);
}

void ExpectMatchesGolden(const nlohmann::json& got, const std::string& relative, const std::string& context,
                         int indent) {
  const nlohmann::json golden = GoldenFor(got, relative, indent);
  EXPECT_EQ(got, golden) << relative << "\ngot:\n" << got.dump(2) << (context.empty() ? "" : "\n" + context);
}

}  // namespace faultline::testing
