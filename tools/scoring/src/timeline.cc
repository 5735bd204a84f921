#include "faultline/scoring/timeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "drawing.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/isolator.h"
#include "faultline/record/isolation_lists.h"
#include "faultline/scoring/scoring.h"
#include "feature_replay.h"

namespace faultline::scoring {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The class the exact isolator names on `result` (internal::Predict, as the report scores it).
std::string NamedClass(const isolation::IsolatorModel& model, const isolation::IsolationResult& result,
                       double threshold) {
  std::vector<internal::Candidate> ranked;
  for (const record::Candidate& c : record::CandidatesOf(model, result)) ranked.push_back({c.model, c.type, c.probability, c.calibrated});
  return internal::Predict(ranked, threshold, true).label.class_label;
}

// ---- Drawing ----

// Layout in pixels: a band on top for the action names, the y tick labels on the left, the
// x tick labels and the axis label below, the legend on the right.
constexpr int kTopPx = 30;
constexpr int kLeftPx = 46;
constexpr int kBottomPx = 34;
constexpr int kLegendRowPx = 14;
constexpr double kTextScale = 0.4;

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kAxisGrey(110, 110, 110);
const cv::Scalar kBoundaryGrey(170, 170, 170);
const cv::Scalar kGridGrey(232, 232, 232);
const cv::Scalar kFailedShade(225, 225, 252);  // light red behind a failed action
const cv::Scalar kFaultRed(40, 39, 214);       // BGR of matplotlib's tab:red
const cv::Scalar kCursor(200, 120, 0);

// BGR of matplotlib's tab10 without red (the faults' colour) and grey (the boundaries').
const cv::Scalar kSeriesColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {189, 103, 148},
                                     {75, 86, 140},  {194, 119, 227}, {34, 189, 188}, {207, 190, 23}};
constexpr int kNumSeriesColours = static_cast<int>(sizeof(kSeriesColours) / sizeof(kSeriesColours[0]));

// A tick step of 1, 2 or 5 times a power of ten giving at most `max_ticks` ticks over `span`.
double TickStep(double span, int max_ticks) {
  const double raw = span / std::max(max_ticks, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

void DashedLine(cv::Mat* image, cv::Point a, cv::Point b, const cv::Scalar& colour, int dash_px) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  for (double s = 0.0; s < length; s += 2.0 * dash_px) {
    const double e = std::min(s + dash_px, length);
    const auto at = [&](double d) {
      return cv::Point(a.x + static_cast<int>(std::lround((b.x - a.x) * d / length)),
                       a.y + static_cast<int>(std::lround((b.y - a.y) * d / length)));
    };
    cv::line(*image, at(s), at(e), colour, 1);
  }
}

void PutText(cv::Mat* image, const std::string& text, int x, int y, const cv::Scalar& colour) {
  cv::putText(*image, text, cv::Point(x, y), internal::kFont, kTextScale, colour, 1, cv::LINE_AA);
}

// Text on a white box, legible over the lines it crosses.
void PutLabel(cv::Mat* image, const std::string& text, int x, int y, const cv::Scalar& colour) {
  cv::rectangle(*image, cv::Rect(x - 1, y - 10, internal::TextWidth(text, kTextScale, 1) + 2, 13), kWhite, cv::FILLED);
  PutText(image, text, x, y, colour);
}

// A vertical mark at x with its label at height y, right of the line if it fits, else left.
void LabelledVertical(cv::Mat* image, int x, int top, int bottom, int label_y, const std::string& label,
                      const cv::Scalar& colour, bool dashed, int right_edge) {
  if (dashed) {
    DashedLine(image, {x, top}, {x, bottom}, colour, 4);
  } else {
    cv::line(*image, {x, top}, {x, bottom}, colour, 1);
  }
  const int w = internal::TextWidth(label, kTextScale, 1);
  const int lx = x + 4 + w <= right_edge ? x + 4 : x - 4 - w;
  PutLabel(image, label, lx, label_y, colour);
}

void CheckSize(int width, int height) {
  if (width < 320 || height < 120) {
    throw std::invalid_argument(
        fmt::format("belief timeline: {} x {} px is below the smallest plot, 320 x 120", width, height));
  }
}

}  // namespace

BeliefTimeline TimelineFromRecord(const record::EpisodeRecord& record, const isolation::IsolatorParams& params,
                                  const std::string& where) {
  if (record.features.empty()) {
    throw InputError(where + ": the record holds no features (the per-tick symbols): no belief timeline can be made");
  }
  const isolation::IsolatorModel model = internal::ReplayModel(record, params);
  const std::size_t n = static_cast<std::size_t>(model.num_instances());
  BeliefTimeline timeline;
  timeline.threshold = params.threshold;
  std::vector<std::vector<double>> p(n);
  std::vector<bool> related(n, false);
  // Sets the latest tick's value of every instance from an isolation on the state then.
  const auto set_last = [&](const isolation::IsolationResult& result) {
    for (std::vector<double>& series : p) series.back() = kNaN;
    for (const isolation::ModelBelief& b : result.beliefs) p[static_cast<std::size_t>(b.instance)].back() = b.probability;
  };
  for (const record::ActionOutcome& a : record.actions) {
    if (a.ran) timeline.actions.push_back({a.action, a.start_s, a.end_s, a.status == "failure"});
  }

  internal::ReplayHooks hooks;
  hooks.tick = [&](const internal::ReplayStep& step, std::size_t t, const isolation::IsolatorState& state) {
    const double time = step.features->times_s[t];
    timeline.times_s.push_back(time);
    for (std::vector<double>& series : p) series.push_back(kNaN);
    for (int i : state.active()) related[static_cast<std::size_t>(i)] = true;
    // The belief had the action ended now: close the open nodes of a copy.
    isolation::IsolatorState ended = state;
    isolation::EndAction(model, time, &ended);
    set_last(isolation::Isolate(model, ended, isolation::VerticalMode::kExact));
  };
  hooks.step_end = [&](const internal::ReplayStep& step, const isolation::IsolatorState& state) {
    const std::vector<double>& times = step.features->times_s;
    const isolation::IsolationResult result = isolation::Isolate(model, state, isolation::VerticalMode::kExact);
    // The step's last tick as the isolators leave the step: for the detecting action with
    // the detection's check observed, as Reisolate isolates.
    if (!times.empty()) set_last(result);
    if (step.look && !times.empty()) timeline.actions.push_back({step.action, times.front(), times.back(), false});
    if (step.detecting || step.look) {
      const double end = times.empty() ? record.detection->time_s : times.back();
      timeline.isolation = TimelineMark{end, "isolated: " + NamedClass(model, result, params.threshold)};
    }
  };
  internal::ReplayFeatures(record, model, where, hooks);

  for (std::size_t i = 0; i < n; ++i) {
    if (related[i]) timeline.series.push_back({model.instances()[i].name, std::move(p[i])});
  }
  for (const record::FaultTruth& f : record.faults) {
    if (!f.started) continue;
    timeline.fault_onsets.push_back(
        {f.start_s, fmt::format("{}/{}{}", f.type, f.mode, f.manifested ? "" : " (unmanifested)")});
  }
  if (record.detection) timeline.detection = TimelineMark{record.detection->time_s, "detected: " + record.detection->check};
  return timeline;
}

void DrawTimeline(const BeliefTimeline& timeline, double cursor_s, int width, int height, std::uint8_t* bgr) {
  if (bgr == nullptr) throw std::invalid_argument("DrawTimeline: null image buffer");
  CheckSize(width, height);
  cv::Mat image(height, width, CV_8UC3, bgr);
  image.setTo(kWhite);
  const bool cursor = std::isfinite(cursor_s);
  const double until = cursor ? cursor_s : std::numeric_limits<double>::infinity();

  // The legend's width: the longest model name beside a line sample, at most a quarter of the image.
  int legend_px = 0;
  for (const TimelineSeries& s : timeline.series) {
    legend_px = std::max(legend_px, internal::TextWidth(s.model, kTextScale, 1) + 34);
  }
  legend_px = std::min(legend_px, width / 4);
  const int x0 = kLeftPx, x1 = width - 10 - legend_px, y0 = kTopPx, y1 = height - kBottomPx;

  double t_max = 0.0;
  if (!timeline.times_s.empty()) t_max = std::max(t_max, timeline.times_s.back());
  for (const TimelineAction& a : timeline.actions) t_max = std::max(t_max, a.end_s);
  for (const TimelineMark& m : timeline.fault_onsets) t_max = std::max(t_max, m.time_s);
  if (timeline.detection) t_max = std::max(t_max, timeline.detection->time_s);
  if (timeline.isolation) t_max = std::max(t_max, timeline.isolation->time_s);
  if (!(t_max > 0.0)) t_max = 1.0;
  const auto px = [&](double t) { return x0 + static_cast<int>(std::lround((x1 - x0) * std::clamp(t / t_max, 0.0, 1.0))); };
  const auto py = [&](double p) { return y1 - static_cast<int>(std::lround((y1 - y0) * std::clamp(p, 0.0, 1.0))); };

  // Actions: failed ones shaded, boundaries as vertical lines, names in the top band.
  for (const TimelineAction& a : timeline.actions) {
    if (a.start_s > until) continue;
    const int left = px(a.start_s), right = px(std::min(a.end_s, until));
    if (a.failed && right > left) cv::rectangle(image, cv::Rect(left, y0, right - left, y1 - y0), kFailedShade, cv::FILLED);
  }
  // Horizontal grid at 0.25 steps.
  for (int k = 1; k < 4; ++k) cv::line(image, {x0, py(0.25 * k)}, {x1, py(0.25 * k)}, kGridGrey, 1);
  int name_row = 0;
  for (const TimelineAction& a : timeline.actions) {
    if (a.start_s > until) continue;
    const int left = px(a.start_s), right = px(a.end_s);
    cv::line(image, {left, y0 - 4}, {left, y1}, kBoundaryGrey, 1);
    if (a.end_s <= until) cv::line(image, {right, y0 - 4}, {right, y1}, kBoundaryGrey, 1);
    // Names on two alternating rows, so that short neighbours do not run into each other.
    const int room = std::max(2 * (right - left) - 4, 0);
    const std::string name = internal::Fit(a.name, kTextScale, 1, std::min(room, 2 * (x1 - x0) / 3));
    const int w = internal::TextWidth(name, kTextScale, 1);
    const int centre = std::clamp((left + right) / 2, x0 + w / 2, width - 2 - w / 2);
    internal::PutCentred(&image, name, centre, name_row % 2 == 0 ? 12 : 25, kTextScale, a.failed ? kFaultRed : kBlack);
    ++name_row;
  }

  // Axes with ticks and labels.
  cv::rectangle(image, cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1), kAxisGrey, 1);
  for (int k = 0; k <= 4; ++k) {
    const double p = 0.25 * k;
    cv::line(image, {x0 - 4, py(p)}, {x0, py(p)}, kAxisGrey, 1);
    if (k % 2 == 0) {
      const std::string tick = fmt::format("{:.1f}", p);
      PutText(&image, tick, x0 - 6 - internal::TextWidth(tick, kTextScale, 1), py(p) + 4, kBlack);
    }
  }
  internal::PutVertical(&image, "P(failure)", cv::Rect(0, y0, 16, y1 - y0), kTextScale, false);
  const double step = TickStep(t_max, std::max((x1 - x0) / 70, 2));
  for (double t = 0.0; t <= t_max + 1e-9 * t_max; t += step) {
    cv::line(image, {px(t), y1}, {px(t), y1 + 4}, kAxisGrey, 1);
    internal::PutCentred(&image, fmt::format("{:g}", std::round(t * 1e6) / 1e6), px(t), y1 + 16, kTextScale, kBlack);
  }
  internal::PutCentred(&image, "time [s]", (x0 + x1) / 2, height - 4, kTextScale, kBlack);

  // The threshold, dashed, labelled at its right end over the beliefs.
  const int ty = py(timeline.threshold);
  DashedLine(&image, {x0, ty}, {x1, ty}, kBlack, 6);
  const std::string threshold = fmt::format("threshold {:g}", timeline.threshold);

  // The beliefs: polylines broken where a model has no belief yet.
  std::vector<cv::Point> run;
  for (std::size_t s = 0; s < timeline.series.size(); ++s) {
    const cv::Scalar& colour = kSeriesColours[s % kNumSeriesColours];
    const std::vector<double>& p = timeline.series[s].p_failure;
    run.clear();
    const auto flush = [&] {
      if (run.size() == 1) cv::circle(image, run.front(), 2, colour, cv::FILLED, cv::LINE_AA);
      if (run.size() > 1) cv::polylines(image, run, false, colour, 2, cv::LINE_AA);
      run.clear();
    };
    for (std::size_t t = 0; t < p.size() && t < timeline.times_s.size() && timeline.times_s[t] <= until; ++t) {
      if (std::isfinite(p[t])) {
        run.emplace_back(px(timeline.times_s[t]), py(p[t]));
      } else {
        flush();
      }
    }
    flush();
  }

  PutLabel(&image, threshold, x1 - 4 - internal::TextWidth(threshold, kTextScale, 1), ty - 4, kBlack);

  // Truth: red triangles on the time axis at each fault's onset, labels stacked above.
  int onset_row = 0;
  for (const TimelineMark& m : timeline.fault_onsets) {
    if (m.time_s > until) continue;
    const int x = px(m.time_s);
    const std::vector<cv::Point> triangle = {{x, y1 - 9}, {x - 6, y1 + 1}, {x + 6, y1 + 1}};
    cv::fillConvexPoly(image, triangle, kFaultRed, cv::LINE_AA);
    DashedLine(&image, {x, y0}, {x, y1 - 9}, kFaultRed, 2);
    const std::string label = "fault: " + m.label;
    const int w = internal::TextWidth(label, kTextScale, 1);
    const int lx = x + 8 + w <= x1 ? x + 8 : x - 8 - w;
    PutLabel(&image, label, lx, y1 - 4 - 13 * onset_row, kFaultRed);
    ++onset_row;
  }
  if (timeline.detection && timeline.detection->time_s <= until) {
    LabelledVertical(&image, px(timeline.detection->time_s), y0, y1, y0 + 12, timeline.detection->label, kBlack, true, x1);
  }
  if (timeline.isolation && timeline.isolation->time_s <= until) {
    LabelledVertical(&image, px(timeline.isolation->time_s), y0, y1, y0 + 26, timeline.isolation->label, kBlack, false,
                     x1);
  }
  if (cursor && cursor_s >= 0.0) {
    const int x = px(cursor_s);
    cv::line(image, {x, y0}, {x, y1}, kCursor, 2);
  }

  // Legend: a line sample and each model's name, cut to fit.
  const int lx = x1 + 10;
  for (std::size_t s = 0; s < timeline.series.size(); ++s) {
    const int y = y0 + 8 + kLegendRowPx * static_cast<int>(s);
    if (y > height - 4) break;
    cv::line(image, {lx, y - 4}, {lx + 20, y - 4}, kSeriesColours[s % kNumSeriesColours], 2, cv::LINE_AA);
    PutText(&image, internal::Fit(timeline.series[s].model, kTextScale, 1, width - lx - 28), lx + 26, y, kBlack);
  }
  if (timeline.times_s.empty()) internal::PutCentred(&image, "no ticks", (x0 + x1) / 2, (y0 + y1) / 2, 0.5, kAxisGrey);
}

std::vector<unsigned char> TimelinePng(const BeliefTimeline& timeline, int width, int height) {
  CheckSize(width, height);
  cv::Mat image(height, width, CV_8UC3);
  DrawTimeline(timeline, kNaN, width, height, image.data);
  return internal::EncodePng(image);
}

}  // namespace faultline::scoring
