// `faultline replay DIR --episode K [--without-fault I ...] [--video FILE.mp4] [--timeline FILE.png]
// [--frames DIR] [--out FILE] [--allow-changed-files]`: runs
// episode K of the campaign recorded in DIR again (campaign/replay.h) and compares its
// record with the stored one. Prints "replayed record equals the stored one" (exit 0) or
// the first differing field (exit kExitReplayDiffers, 4); the replayed record goes to FILE
// when asked for. With --without-fault the episode runs without those faults (a
// counterfactual) and the comparison says, model by model, whether the symbols the
// isolator read changed, and what each isolator gave the removed faults' models (exit 0:
// the counterfactual is meant to differ). A missing folder, campaign.json, episode or
// fault, or a corrupt record, is an input error (exit 1), and so are campaign files that
// no longer resolve to the recorded campaign, unless --allow-changed-files (a warning then
// names the change).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "output_paths.h"
#include "video_option.h"
#include "faultline/campaign/replay.h"
#include "faultline/common/files.h"
#include "faultline/record/record_diff.h"
#include "faultline/record/summary.h"
#include "faultline/video/episode_video.h"

namespace faultline::cli {

void AddReplayCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto episode = std::make_shared<int>(0);
  auto options = std::make_shared<testbed::EpisodeOptions>();
  auto out_path = std::make_shared<std::string>();
  auto video_path = std::make_shared<std::string>();
  auto allow_changed = std::make_shared<bool>(false);
  auto without = std::make_shared<std::vector<int>>();
  CLI::App* c = app.add_subcommand(
      "replay", "Run one episode of a recorded campaign again and compare its record with the stored one");
  c->add_option("dir", *dir, "The campaign's output folder (campaign.json, episodes*.jsonl)")->required();
  c->add_option("--episode", *episode, "Episode index")->required()->check(CLI::NonNegativeNumber);
  c->add_option("--without-fault", *without,
                "Run the episode without this fault (its index in the record's faults, from 0; repeat for more): "
                "the counterfactual, read against the stored record")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--out", *out_path, "Write the replayed record (one JSON line) to this file")->check(OutputFile());
  c->add_option("--frames", options->frames_dir,
                "Write per tick RGB PNG, depth PNG (mm), segmented PCD and predicates JSON here")
      ->check(OutputDirectory());
  AddVideoOption(c, video_path.get());
  auto timeline_path = std::make_shared<std::string>();
  AddTimelineOption(c, timeline_path.get());
  c->add_flag("--allow-changed-files", *allow_changed,
              "Run even when the campaign's files changed since it ran (a warning names the first change; the "
              "episode is the same one when only the isolator's parameters changed)");
  c->callback([dir, episode, options, out_path, video_path, timeline_path, allow_changed, without] {
    std::optional<video::EpisodeVideo> video;
    if (!video_path->empty()) options->observer = &video.emplace(*video_path);
    const campaign::ReplayOutcome outcome = campaign::ReplayEpisode(*dir, *episode, *options, *allow_changed, *without);
    if (!outcome.changed_files.empty()) std::cerr << "faultline: warning: " << outcome.changed_files << "\n";
    if (video) video->Finish(outcome.replayed);
    WriteTimeline(*timeline_path, outcome.replayed, outcome.params);
    record::PrintEpisodeSummary(outcome.replayed, std::cerr);
    if (!out_path->empty()) common::WriteFileAtomic(*out_path, record::ToJson(outcome.replayed).dump() + "\n");
    if (!without->empty()) {
      std::cout << "counterfactual of episode " << *episode << " (" << outcome.stored_where << ")\n"
                << record::CounterfactualComparison(outcome.stored, outcome.replayed, outcome.removed);
      return;
    }
    if (!outcome.difference) {
      std::cout << "replayed record equals the stored one (" << outcome.stored_where << ")\n";
      return;
    }
    std::cout << "replayed record differs from the stored one (" << outcome.stored_where
              << "): " << *outcome.difference << "\n"
              << std::flush;
    throw ExitWith{kExitReplayDiffers};
  });
}

}  // namespace faultline::cli
