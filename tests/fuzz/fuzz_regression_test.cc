// Every fuzz target's seed corpus (tests/fuzz/corpus/<target>/) and the inputs that once
// crashed it (tests/fuzz/regressions/<target>/, kept by tools/fuzz.sh) run through the
// target's entry function in the normal build, without libFuzzer: a found crash stays
// fixed, and the entry functions stay compiled and passing on every input they start from.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_targets.h"
#include "test_paths.h"

namespace faultline::fuzz {
namespace {

namespace fs = std::filesystem;
using Entry = int (*)(const std::uint8_t*, std::size_t);

// The regular files under tests/fuzz/<kind>/<target>/ (none when the folder is absent).
std::vector<fs::path> Inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = faultline::testing::SourcePath("tests/fuzz/" + kind + "/" + target);
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void RunAll(const std::string& target, Entry entry, bool corpus_required) {
  int n = 0;
  for (const std::string kind : {"corpus", "regressions"}) {
    for (const fs::path& p : Inputs(kind, target)) {
      SCOPED_TRACE(p.string());
      std::ifstream in(p, std::ios::binary);
      ASSERT_TRUE(in) << "cannot read " << p;
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
      ++n;
    }
  }
  if (corpus_required) {
    EXPECT_GT(n, 0) << "no inputs for " << target;
  }
}

TEST(FuzzRegression, ParamsYamlInputsPass) { RunAll("params_yaml", &ParamsYamlInput, true); }
TEST(FuzzRegression, TraceFileInputsPass) { RunAll("trace_file", &TraceFileInput, true); }
TEST(FuzzRegression, EpisodeRecordInputsPass) { RunAll("episode_record", &EpisodeRecordInput, true); }
#ifdef FAULTLINE_FUZZ_READERS
TEST(FuzzRegression, ScenarioYamlInputsPass) { RunAll("scenario_yaml", &ScenarioYamlInput, true); }
TEST(FuzzRegression, CampaignYamlInputsPass) { RunAll("campaign_yaml", &CampaignYamlInput, true); }
TEST(FuzzRegression, UrdfModelInputsPass) { RunAll("urdf_model", &UrdfModelInput, true); }
#endif

}  // namespace
}  // namespace faultline::fuzz
