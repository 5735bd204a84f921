#pragma once
// Private to scoring: the text and encoding helpers every figure of the report shares
// (OpenCV types are fine here: this header is not installed).

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace faultline::scoring::internal {

inline constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

/// Width in pixels of `text` in kFont.
int TextWidth(const std::string& text, double scale, int thickness);

/// `text`, shortened with ".." until it fits in max_px (possibly to "..").
std::string Fit(const std::string& text, double scale, int thickness, int max_px);

/// Text centred horizontally on x, with its baseline at y.
void PutCentred(cv::Mat* image, const std::string& text, int x, int y, double scale, const cv::Scalar& colour,
                int thickness = 1);

/// Draws `text` reading bottom to top into the rectangle `box` of `image`; `right_align`
/// puts the text's end at the top of the box, else the text is centred.
void PutVertical(cv::Mat* image, const std::string& text, const cv::Rect& box, double scale, bool right_align);

/// `image` encoded as PNG; throws std::runtime_error if OpenCV cannot.
std::vector<unsigned char> EncodePng(const cv::Mat& image);

}  // namespace faultline::scoring::internal
