#pragma once
/// @file
/// The episode video (DESIGN.md section 7, debug output): an MP4 with one frame per
/// perception tick, at the camera rate, for a person to see why the isolator concluded
/// what it did. Layout (VideoLayout):
///   top left   the robot's camera image as perception consumed it, with what perception
///              made of it: each detection's outline, name and score, the segments that
///              matched no object, and where the monitor expects the objects (projected
///              through the believed camera pose; grey when expected out of view);
///   top right  a fixed overview camera that sees the whole scene (ground truth), with a
///              magenta marker where the robot believes its base is when that differs
///              from the truth; under it a caption: the step, the monitor's last verdict,
///              the detection (action, check, reason), the injected faults that have
///              started, the believed pose's error, and on the last frame the isolation;
///   bottom     the belief timeline: each active model's P(failure) over time
///              (isolation::RunningFailureProbability), the actions, fault onsets,
///              detection, isolation and a cursor at the frame's time.
/// Use it as testbed::EpisodeOptions::observer, then Finish() with the episode's record.
/// The file appears only when finished: frames go to a temporary beside it that is
/// renamed over it (common::CommitTemporary), and removed when the video is abandoned.

#include <memory>
#include <string>

#include "faultline/record/episode_record.h"
#include "faultline/testbed/episode_observer.h"

namespace faultline::video {

/// Sizes of the video's panels [px]. The frame is (camera width + overview_width) wide and
/// max(camera height, overview_height + caption_height) + strip_height high.
struct VideoLayout {
  int overview_width = 480;
  int overview_height = 360;
  int caption_height = 120;
  int strip_height = 200;
};

class EpisodeVideo final : public testbed::EpisodeObserver {
 public:
  /// Prepares the video of one episode at `path` (an .mp4): checks that it can be written
  /// and creates the temporary beside it; the encoder opens at the first tick, with the
  /// episode's camera size and rate. Throws InputError naming `path` when it cannot be
  /// written (then, or at the first tick when the encoder refuses it).
  explicit EpisodeVideo(const std::string& path, const VideoLayout& layout = {});
  /// Removes the temporary file unless Finish() succeeded.
  ~EpisodeVideo() override;
  EpisodeVideo(const EpisodeVideo&) = delete;
  EpisodeVideo& operator=(const EpisodeVideo&) = delete;

  void OnTick(const testbed::TickView& view) override;
  void OnActionEnd(int action_index, const testbed::Verdict& verdict, double time_s) override;

  /// Writes the last frame (with the isolation `record` ends with), closes the file and
  /// renames it to the path given. Throws InputError naming the path on a write failure or
  /// when no tick was observed.
  void Finish(const record::EpisodeRecord& record);

  int frames() const;  ///< written so far (the last tick's frame is written by Finish)
  int width() const;   ///< frame size [px]
  int height() const;

  struct Impl;  ///< OpenCV, the overview camera and the timeline; defined in episode_video.cc

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace faultline::video
