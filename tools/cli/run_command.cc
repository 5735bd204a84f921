// `faultline run SCENARIO.yaml [--seed N] [--params P.yaml] [--control MODE] [--out FILE]
// [--frames DIR] [--trace FILE] [--video FILE.mp4] [--timeline FILE.png] [--profile]`: one headless episode with
// perception, the monitor and the isolator in
// the loop (testbed/scenario_runs.h). The record (one JSON line) goes to FILE or stdout; a
// summary for people to stderr (record/summary.h).
#include <charconv>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "commands.h"
#include "control_option.h"
#include "output_paths.h"
#include "video_option.h"
#include "faultline/common/data_paths.h"
#include "faultline/common/files.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/record/summary.h"
#include "faultline/testbed/scenario_runs.h"
#include "faultline/video/episode_video.h"

namespace faultline::cli {
namespace {

// A seed is a decimal integer in [0, 2^64 - 1]: CLI11 alone would wrap -1 to 2^64 - 1 and
// saturate longer numbers.
CLI::Validator SeedValidator() {
  return CLI::Validator(
      [](std::string& text) {
        std::uint64_t seed = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, seed);
        if (text.empty() || error != std::errc() || stop != end) {
          return "expected a decimal integer from 0 to 18446744073709551615, got '" + text + "'";
        }
        return std::string();
      },
      "SEED");
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<testbed::ScenarioRunOptions>();
  auto out_path = std::make_shared<std::string>();
  auto video_path = std::make_shared<std::string>();
  CLI::App* run = app.add_subcommand("run", "Run one episode of a scenario headless and print its JSON record");
  run->add_option("scenario", options->scenario_path, "Scenario YAML file")->required();
  run->add_option("--seed", options->seed, "Episode seed, 0 to 2^64-1 (default: the scenario's seed)")
      ->check(SeedValidator());
  run->add_option("--params", options->params_path, "Isolator parameter file (default: the bundled one)")
      ->check(CLI::ExistingFile);
  AddControlOption(run, &options->control, "the scenario's `control`");
  run->add_option("--out", *out_path, "Write the JSON line to this file (- or none: stdout)")->check(OutputFile());
  run->add_option("--frames", options->episode.frames_dir,
                  "Write per tick RGB PNG, depth PNG (mm), segmented PCD and predicates JSON here")
      ->check(OutputDirectory());
  run->add_option("--trace", options->episode.trace_path,
                  "Write the isolator's inputs as a plan trace (replay it with `faultline isolate`)")
      ->check(OutputFile());
  AddVideoOption(run, video_path.get());
  auto timeline_path = std::make_shared<std::string>();
  AddTimelineOption(run, timeline_path.get());
  run->add_flag("--profile", options->episode.profile,
                "Time each stage of the loop; the record gets a `profile` and stderr its table");
  run->callback([options, out_path, video_path, timeline_path] {
    std::optional<video::EpisodeVideo> video;
    if (!video_path->empty()) options->episode.observer = &video.emplace(*video_path);
    const record::EpisodeRecord record = testbed::RunScenarioFile(*options);
    if (video) video->Finish(record);
    WriteTimeline(*timeline_path, record,
                  isolation::LoadParamsFile(options->params_path.empty() ? common::DefaultParamsPath()
                                                                         : options->params_path));
    record::PrintEpisodeSummary(record, std::cerr);
    if (record.profile) std::cerr << "\n" << record::ProfileTable(*record.profile, 1, record.ticks);
    const std::string line = record::ToJson(record).dump() + "\n";
    if (out_path->empty()) {
      std::cout << line << std::flush;
    } else {
      common::WriteFileAtomic(*out_path, line);
    }
  });
}

}  // namespace faultline::cli
