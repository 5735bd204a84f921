#pragma once
/// @file
/// The belief timeline of one recorded episode: every tick's P(failure) of each model of
/// the headline isolator (the HHMM in exact mode) with the plan's actions, the injected
/// faults' onsets, the detection and the isolation, and a plot of it. The beliefs come
/// from the record's features through the code path of Reisolate (one path: the
/// timeline's value at a step's end is the isolation re-isolating gives there), so no
/// simulator is needed. OpenCV draws the plot and stays out of this header.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"

namespace faultline::scoring {

/// One model's belief over the timeline.
struct TimelineSeries {
  std::string model;  ///< "Vision(red_box)", "Gripper(Robot)", ...
  /// One per BeliefTimeline::times_s: the model's P(failure) (isolation::ModelBelief::
  /// probability, the highest P(z_n = F | evidence) over its nodes) had the running
  /// action ended at that tick. NaN before the model's first related step (it has no
  /// node yet); from then on defined, also through unrelated steps, where it holds
  /// still (the isolator names a model unrelated to the failed action too).
  std::vector<double> p_failure;
};

/// One plan step that ran (the diagnostic look included, as "observe(<object>)").
struct TimelineAction {
  std::string name;  ///< the action's text, "pick-up(red_box)"
  double start_s = 0, end_s = 0;
  bool failed = false;  ///< the monitor's verdict was failure
};

/// A moment worth marking on the timeline.
struct TimelineMark {
  double time_s = 0;
  std::string label;
};

/// Everything DrawTimeline draws.
struct BeliefTimeline {
  std::vector<double> times_s;         ///< one per tick fed to the isolators, ascending
  std::vector<TimelineSeries> series;  ///< each model related to some step, in the model's instance order
  std::vector<TimelineAction> actions;
  /// The record's truth: each started injected fault at its start_s, labelled
  /// "<type>/<mode>" ("gripper/weak"), with " (unmanifested)" when it did not manifest.
  std::vector<TimelineMark> fault_onsets;
  std::optional<TimelineMark> detection;  ///< the record's detection, "detected: <check>"
  /// The end of the last step fed (the look's, or the detecting action's without a look),
  /// labelled "isolated: <class>" with the class the exact isolator names there
  /// (internal::Predict: at or above the threshold, else the top tie).
  std::optional<TimelineMark> isolation;
  double threshold = 0.5;  ///< the params' isolation threshold
};

/// The timeline of `record` under `params` (the ones it ran with reproduce its isolation:
/// the series' values at the last tick are its record's exact list, after the look when
/// there was one). A record without features is an error (it was recorded without them,
/// there is nothing to draw), as are features that do not fit `params`: InputError naming
/// `where` (Reisolate's errors). A record without a detection has a timeline without
/// detection and isolation marks.
BeliefTimeline TimelineFromRecord(const record::EpisodeRecord& record, const isolation::IsolatorParams& params,
                                  const std::string& where);

/// Draws `timeline` into `bgr`, the caller's width x height BGR8 image (row-major, 3 bytes
/// a pixel, no row padding), every pixel overwritten. The x axis spans [0, the latest
/// time in the timeline] (ticks, action ends, marks); what lies after `cursor_s` is not
/// drawn and a vertical cursor line is drawn at it, so a video can pass the whole timeline
/// with the frame's time, or the timeline so far (the same pixels when the actions and marks
/// are the whole episode's, so the axis stays put). A non-finite cursor draws everything
/// without a cursor. Cheap enough for every video frame: about 1.3 ms at 960 x 200 for an
/// episode of 365 ticks and 6 models (2-core development VM, -O2). Throws
/// std::invalid_argument for a size below 320 x 120 or a null buffer.
void DrawTimeline(const BeliefTimeline& timeline, double cursor_s, int width, int height, std::uint8_t* bgr);

/// The whole timeline (no cursor) as an encoded PNG of width x height.
std::vector<unsigned char> TimelinePng(const BeliefTimeline& timeline, int width, int height);

}  // namespace faultline::scoring
