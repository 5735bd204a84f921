// TEMPORARY minimal strip drawing (see belief_timeline.h): deleted when scoring's
// DrawTimeline lands. Lines of P(failure) per model over time, the threshold, action spans
// with their names (failed ones red), fault onsets, detection, isolation and the cursor.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include <opencv2/imgproc.hpp>

#include "belief_timeline.h"

namespace faultline::video::timeline {

void DrawTimeline(const BeliefTimeline& t, double cursor_s, int width, int height, std::uint8_t* bgr) {
  cv::Mat img(height, width, CV_8UC3, bgr);
  img.setTo(cv::Scalar(250, 250, 250));
  const int left = 8, right = width - 8, top = 22, bottom = height - 22;
  const double t0 = t.times_s.empty() ? 0.0 : t.times_s.front();
  const double t1 = std::max(t0 + 1.0, t.times_s.empty() ? 1.0 : t.times_s.back());
  const auto x_of = [&](double s) { return left + static_cast<int>(std::lround((s - t0) / (t1 - t0) * (right - left))); };
  const auto y_of = [&](double p) { return bottom - static_cast<int>(std::lround(p * (bottom - top))); };
  for (const TimelineAction& a : t.actions) {
    const cv::Scalar fill = a.failed ? cv::Scalar(210, 210, 255) : cv::Scalar(235, 235, 235);
    cv::rectangle(img, {x_of(a.start_s), top}, {x_of(a.end_s), bottom}, fill, cv::FILLED);
    cv::line(img, {x_of(a.start_s), top}, {x_of(a.start_s), bottom}, cv::Scalar(150, 150, 150));
    // The name where its span has room for it, cut otherwise.
    std::string name = a.name;
    int baseline = 0;
    const int room = std::max(x_of(a.end_s), x_of(a.start_s) + 40) - x_of(a.start_s) - 4;
    while (!name.empty() && cv::getTextSize(name, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &baseline).width > room) name.pop_back();
    cv::putText(img, name, {x_of(a.start_s) + 2, top - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(60, 60, 60));
  }
  cv::line(img, {left, y_of(t.threshold)}, {right, y_of(t.threshold)}, cv::Scalar(160, 160, 160));
  static const cv::Scalar kColours[] = {{200, 90, 30}, {40, 150, 40}, {30, 30, 200}, {160, 60, 160},
                                        {0, 140, 200}, {120, 120, 0}, {90, 90, 90}};
  for (std::size_t i = 0; i < t.series.size(); ++i) {
    const cv::Scalar c = kColours[i % std::size(kColours)];
    const std::vector<double>& p = t.series[i].p_failure;
    for (std::size_t k = 1; k < p.size() && k < t.times_s.size(); ++k) {
      if (std::isnan(p[k - 1]) || std::isnan(p[k])) continue;
      cv::line(img, {x_of(t.times_s[k - 1]), y_of(p[k - 1])}, {x_of(t.times_s[k]), y_of(p[k])}, c, 2);
    }
    cv::putText(img, t.series[i].model, {left + 4 + static_cast<int>(i) * 150, height - 6}, cv::FONT_HERSHEY_SIMPLEX,
                0.4, c);
  }
  for (const double p : {0.0, t.threshold, 1.0}) {
    cv::putText(img, p == t.threshold ? "threshold" : (p == 0.0 ? "0" : "1"), {right - 60, y_of(p) - 3},
                cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(120, 120, 120));
  }
  // Marks: a line each, labels on their own rows (onsets, detection, isolation), left of
  // the line when they would leave the strip.
  const auto mark = [&](const TimelineMark& m, const cv::Scalar& c, int row) {
    const int x = x_of(m.time_s);
    cv::line(img, {x, top}, {x, bottom}, c, 2);
    int baseline = 0;
    const int w = cv::getTextSize(m.label, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline).width;
    const int at = x + 4 + w > right ? x - 4 - w : x + 4;
    cv::putText(img, m.label, {at, top + 14 + 16 * row}, cv::FONT_HERSHEY_SIMPLEX, 0.4, c, 1, cv::LINE_AA);
  };
  for (const TimelineMark& m : t.fault_onsets) mark(m, cv::Scalar(0, 0, 200), 0);
  if (t.detection) mark(*t.detection, cv::Scalar(0, 120, 255), 1);
  if (t.isolation) mark(*t.isolation, cv::Scalar(120, 0, 120), 2);
  cv::line(img, {x_of(cursor_s), top}, {x_of(cursor_s), bottom}, cv::Scalar(0, 0, 0), 1);
}

}  // namespace faultline::video::timeline
