#pragma once
/// @file
/// PNG figures of the report, drawn with OpenCV and returned encoded (the caller
/// writes them atomically). OpenCV stays out of this header.

#include <string>
#include <vector>

#include "faultline/scoring/scoring.h"

namespace faultline::scoring::internal {

struct ImageSize {
  int width = 0, height = 0;
};

/// Heatmap layout: a title band of 40 px on top; on the left an axis band of 30 px and
/// row labels of 170 px; n x n cells (90 px for up to 8 labels, else 60 px); below the
/// cells column labels (written vertically) of 170 px and an axis band of 30 px; 20 px
/// on the right. So width = 220 + n cell, height = 240 + n cell.
ImageSize HeatmapSize(int labels);

/// Confusion heatmap: cells coloured by the row-normalised rate (white 0 to dark blue
/// 1, grey for a truth row without episodes), each with its count and rate.
std::vector<unsigned char> ConfusionHeatmapPng(const Confusion& confusion, const std::string& title);

/// Reliability diagram size: 600 x 560 px.
inline constexpr ImageSize kReliabilitySize{600, 560};

/// Observed frequency per probability bin (bars, with counts) against the diagonal.
std::vector<unsigned char> ReliabilityPng(const Calibration& calibration, const std::string& title);

}  // namespace faultline::scoring::internal
