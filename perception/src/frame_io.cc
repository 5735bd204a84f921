// Debugging images of a frame (`faultline run --frames`, `faultline render`).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "faultline/perception/perception.h"
#include "frame_check.h"

namespace faultline::perception {

namespace {

void Write(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write image '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write image '" + path + "'");
}

}  // namespace

void SaveRgbPng(const std::string& path, const RgbdFrame& frame) {
  internal::ValidateFrame(frame);
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                    const_cast<std::uint8_t*>(frame.rgb8.data()));
  cv::Mat bgr;  // OpenCV writes BGR
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  Write(path, bgr);
}

void SaveDepthPngMm(const std::string& path, const RgbdFrame& frame) {
  internal::ValidateFrame(frame);
  cv::Mat mm(frame.height, frame.width, CV_16UC1);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const double z_mm =
          1000.0 * frame.depth_m[static_cast<std::size_t>(v) * frame.width + u];
      const bool readable = std::isfinite(z_mm) && z_mm > 0.0 && z_mm < 65535.5;
      mm.at<std::uint16_t>(v, u) =
          readable ? static_cast<std::uint16_t>(std::lround(z_mm)) : std::uint16_t{0};
    }
  }
  Write(path, mm);
}

}  // namespace faultline::perception
