#pragma once
/// @file
/// Camera configuration as read from a scenario's `camera:` block.

namespace faultline::sim {

struct CameraParams {
  int width = 640;
  int height = 480;
  double fov_deg = 58.0;   ///< vertical field of view
  double rate_hz = 10.0;   ///< perception ticks per simulated second
  double near_m = 0.05;    ///< near clipping plane
  double far_m = 10.0;     ///< far clipping plane; depth beyond reads 0 (no return)

  bool operator==(const CameraParams&) const = default;
};

}  // namespace faultline::sim
