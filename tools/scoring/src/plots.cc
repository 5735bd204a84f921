#include "faultline/scoring/plots.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "drawing.h"

namespace faultline::scoring::internal {
namespace {

constexpr int kTitlePx = 40;   // title band
constexpr int kAxisPx = 30;    // "truth" / "prediction" band
constexpr int kLabelPx = 170;  // row and column label bands
constexpr int kRightPx = 20;

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGrid(200, 200, 200);
const cv::Scalar kEmptyRow(225, 225, 225);
const cv::Scalar kDarkBlue(107, 48, 8);  // BGR of the end of matplotlib's "Blues"
const cv::Scalar kBar(180, 119, 31);     // BGR of matplotlib's tab:blue
const cv::Scalar kGap(40, 39, 214);      // BGR of tab:red

int CellPx(int labels) { return labels <= 8 ? 90 : 60; }

cv::Scalar Blend(double rate) {
  const double r = std::clamp(rate, 0.0, 1.0);
  return cv::Scalar(255.0 + r * (kDarkBlue[0] - 255.0), 255.0 + r * (kDarkBlue[1] - 255.0),
                    255.0 + r * (kDarkBlue[2] - 255.0));
}

}  // namespace

ImageSize HeatmapSize(int labels) {
  const int cell = CellPx(labels);
  return {kAxisPx + kLabelPx + labels * cell + kRightPx, kTitlePx + labels * cell + kLabelPx + kAxisPx};
}

std::vector<unsigned char> ConfusionHeatmapPng(const Confusion& confusion, const std::string& title) {
  const int n = static_cast<int>(confusion.labels.size());
  const int cell = CellPx(n);
  const ImageSize size = HeatmapSize(n);
  cv::Mat image(size.height, size.width, CV_8UC3, kWhite);
  const int x0 = kAxisPx + kLabelPx, y0 = kTitlePx;
  const double count_scale = cell >= 90 ? 0.6 : 0.45, rate_scale = cell >= 90 ? 0.45 : 0.35;
  const double label_scale = 0.45;

  cv::putText(image, Fit(title, 0.6, 1, size.width - 20), cv::Point(10, 27), kFont, 0.6, kBlack, 1, cv::LINE_AA);
  for (int i = 0; i < n; ++i) {
    int row_total = 0;
    for (int j = 0; j < n; ++j) row_total += confusion.counts[i][j];
    for (int j = 0; j < n; ++j) {
      const int count = confusion.counts[i][j];
      const cv::Rect box(x0 + j * cell, y0 + i * cell, cell, cell);
      const double rate = row_total > 0 ? static_cast<double>(count) / row_total : 0.0;
      cv::rectangle(image, box, row_total > 0 ? Blend(rate) : kEmptyRow, cv::FILLED);
      cv::rectangle(image, box, kGrid, 1);
      const cv::Scalar ink = rate > 0.5 ? kWhite : kBlack;
      const int cx = box.x + cell / 2, cy = box.y + cell / 2;
      PutCentred(&image, std::to_string(count), cx, cy - 2, count_scale, ink, 2);
      PutCentred(&image, row_total > 0 ? fmt::format("{:.2f}", rate) : "-", cx, cy + cell / 4, rate_scale, ink);
    }
    // Row label, right-aligned against the cells.
    const std::string label = Fit(confusion.labels[i], label_scale, 1, kLabelPx - 10);
    cv::putText(image, label, cv::Point(x0 - 6 - TextWidth(label, label_scale, 1), y0 + i * cell + cell / 2 + 5), kFont,
                label_scale, kBlack, 1, cv::LINE_AA);
    // Column label, vertical, ending at the cells.
    PutVertical(&image, confusion.labels[i], cv::Rect(x0 + i * cell, y0 + n * cell, cell, kLabelPx), label_scale, true);
  }
  PutVertical(&image, "truth", cv::Rect(0, y0, kAxisPx, n * cell), 0.55, false);
  PutCentred(&image, "prediction", x0 + n * cell / 2, y0 + n * cell + kLabelPx + 20, 0.55, kBlack);
  return EncodePng(image);
}

std::vector<unsigned char> ReliabilityPng(const Calibration& calibration, const std::string& title) {
  cv::Mat image(kReliabilitySize.height, kReliabilitySize.width, CV_8UC3, kWhite);
  constexpr int kX0 = 90, kY0 = 80, kSide = 400;  // plot square; probability 0..1 over kSide px
  const auto px = [](double v) { return static_cast<int>(std::lround(v * kSide)); };

  cv::putText(image, Fit(title, 0.6, 1, kReliabilitySize.width - 20), cv::Point(10, 27), kFont, 0.6, kBlack, 1,
              cv::LINE_AA);
  const std::string stats = calibration.pairs > 0 ? fmt::format("Brier {:.4f}   ECE {:.4f}   pairs {}",
                                                                calibration.brier, calibration.ece, calibration.pairs)
                                                  : std::string("no detections: no (probability, outcome) pairs");
  cv::putText(image, stats, cv::Point(10, 55), kFont, 0.5, kBlack, 1, cv::LINE_AA);

  for (int b = 0; b < kCalibrationBins; ++b) {
    const CalibrationBin& bin = calibration.bins[b];
    if (bin.count == 0) continue;
    const int left = kX0 + px(bin.lower) + 3, right = kX0 + px(bin.upper) - 3;
    const int top = kY0 + kSide - px(bin.observed_frequency);
    cv::rectangle(image, cv::Point(left, top), cv::Point(right, kY0 + kSide), kBar, cv::FILLED);
    // Where the bar would end if the bin were calibrated.
    const int expected = kY0 + kSide - px(bin.mean_probability);
    cv::line(image, cv::Point(left - 2, expected), cv::Point(right + 2, expected), kGap, 3);
    PutCentred(&image, std::to_string(bin.count), (left + right) / 2, kY0 - 6, 0.35, kBlack);
  }
  cv::line(image, cv::Point(kX0, kY0 + kSide), cv::Point(kX0 + kSide, kY0), cv::Scalar(128, 128, 128), 1, cv::LINE_AA);
  cv::rectangle(image, cv::Rect(kX0, kY0, kSide + 1, kSide + 1), kBlack, 1);
  for (int t = 0; t <= 5; ++t) {
    const double v = t / 5.0;
    const std::string tick = fmt::format("{:.1f}", v);
    const int x = kX0 + px(v), y = kY0 + kSide - px(v);
    cv::line(image, cv::Point(x, kY0 + kSide), cv::Point(x, kY0 + kSide + 5), kBlack, 1);
    PutCentred(&image, tick, x, kY0 + kSide + 20, 0.4, kBlack);
    cv::line(image, cv::Point(kX0 - 5, y), cv::Point(kX0, y), kBlack, 1);
    cv::putText(image, tick, cv::Point(kX0 - 35, y + 5), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  }
  PutCentred(&image, "predicted probability (bins of 0.1)", kX0 + kSide / 2, kY0 + kSide + 48, 0.5, kBlack);
  PutVertical(&image, "observed frequency", cv::Rect(10, kY0, 30, kSide), 0.5, false);
  // Legend, right of the plot.
  const int lx = kX0 + kSide + 12;
  cv::rectangle(image, cv::Rect(lx, kY0 + 10, 14, 14), kBar, cv::FILLED);
  cv::putText(image, "observed", cv::Point(lx + 18, kY0 + 22), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  cv::line(image, cv::Point(lx, kY0 + 42), cv::Point(lx + 14, kY0 + 42), kGap, 3);
  cv::putText(image, "mean p", cv::Point(lx + 18, kY0 + 46), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  cv::putText(image, "above the", cv::Point(lx, kY0 + 70), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  cv::putText(image, "plot: pairs", cv::Point(lx, kY0 + 86), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  cv::putText(image, "per bin", cv::Point(lx, kY0 + 102), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  return EncodePng(image);
}

}  // namespace faultline::scoring::internal
