#pragma once
// TEMPORARY, until tools/scoring/include/faultline/scoring/timeline.h lands (issue 16, the
// belief-timeline drawing in scoring): its interface, declared here with a minimal local
// drawing in local_timeline.cc so the video can be built and tested. At the merge, the
// one change: replace everything below the includes with
//   #include "faultline/scoring/timeline.h"
//   namespace faultline::video { namespace timeline = scoring; }
// and delete local_timeline.cc (and its line in CMakeLists.txt).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace faultline::video::timeline {

struct TimelineSeries {
  std::string model;
  std::vector<double> p_failure;  ///< aligned with BeliefTimeline::times_s, NaN where not active
};
struct TimelineAction {
  std::string name;
  double start_s = 0, end_s = 0;
  bool failed = false;
};
struct TimelineMark {
  double time_s = 0;
  std::string label;
};
struct BeliefTimeline {
  std::vector<double> times_s;
  std::vector<TimelineSeries> series;
  std::vector<TimelineAction> actions;
  std::vector<TimelineMark> fault_onsets;
  std::optional<TimelineMark> detection;
  std::optional<TimelineMark> isolation;
  double threshold = 0.5;
};

/// Draws `timeline` with a cursor at `cursor_s` into the caller's `width` x `height` BGR8
/// buffer (row-major, 3 * width * height bytes).
void DrawTimeline(const BeliefTimeline& timeline, double cursor_s, int width, int height, std::uint8_t* bgr);

}  // namespace faultline::video::timeline
