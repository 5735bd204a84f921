#include "drawing.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

namespace faultline::scoring::internal {

int TextWidth(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline).width;
}

std::string Fit(const std::string& text, double scale, int thickness, int max_px) {
  if (TextWidth(text, scale, thickness) <= max_px) return text;
  std::string cut = text;
  while (!cut.empty() && TextWidth(cut + "..", scale, thickness) > max_px) cut.pop_back();
  return cut + "..";
}

void PutCentred(cv::Mat* image, const std::string& text, int x, int y, double scale, const cv::Scalar& colour,
                int thickness) {
  cv::putText(*image, text, cv::Point(x - TextWidth(text, scale, thickness) / 2, y), kFont, scale, colour, thickness,
              cv::LINE_AA);
}

void PutVertical(cv::Mat* image, const std::string& text, const cv::Rect& box, double scale, bool right_align) {
  cv::Mat strip(box.width, box.height, CV_8UC3, cv::Scalar(255, 255, 255));  // rows = box width before rotation
  const std::string fitted = Fit(text, scale, 1, box.height - 8);
  const int w = TextWidth(fitted, scale, 1);
  const int x = right_align ? box.height - 6 - w : (box.height - w) / 2;
  const int y = box.width / 2 + static_cast<int>(std::lround(8.0 * scale / 0.5 / 2.0));
  cv::putText(strip, fitted, cv::Point(x, y), kFont, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  rotated.copyTo((*image)(box));
}

std::vector<unsigned char> EncodePng(const cv::Mat& image) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error("OpenCV could not encode a PNG");
  return png;
}

}  // namespace faultline::scoring::internal
