#pragma once
// `--video FILE.mp4` and `--timeline FILE.png`, shared by the commands that run one episode
// (run, replay).
#include <string>

#include <CLI/CLI.hpp>

#include "output_paths.h"
#include "faultline/common/files.h"
#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"
#include "faultline/scoring/timeline.h"

namespace faultline::cli {

inline CLI::Option* AddVideoOption(CLI::App* command, std::string* path) {
  return command
      ->add_option("--video", *path,
                   "Write the episode video here (MP4, one frame per perception tick: the robot camera with what "
                   "perception made of it, an overview camera, the belief timeline)")
      ->check(OutputFile());
}

inline CLI::Option* AddTimelineOption(CLI::App* command, std::string* path) {
  return command
      ->add_option("--timeline", *path,
                   "Write the episode's belief timeline here (PNG: each model's P(failure) over time, the actions, the "
                   "injected onsets, the detection and the isolation)")
      ->check(OutputFile());
}

/// Size of the `--timeline` image [px]: wide enough for a paper's full column at print resolution.
inline constexpr int kTimelineWidth = 1600, kTimelineHeight = 420;

/// Writes `record`'s belief timeline under `params` to `path` (nothing when `path` is empty).
inline void WriteTimeline(const std::string& path, const record::EpisodeRecord& record,
                          const isolation::IsolatorParams& params) {
  if (path.empty()) return;
  const std::vector<unsigned char> png =
      scoring::TimelinePng(scoring::TimelineFromRecord(record, params, "the episode's record"), kTimelineWidth,
                           kTimelineHeight);
  common::WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

}  // namespace faultline::cli
