#pragma once
/// @file
/// The testbed's one piece of sensor wiring: sim and perception are siblings and share
/// no types, so a rendered sim::CameraFrame is moved into a perception::RgbdFrame here, as
/// a camera driver would hand it over on a real robot. Header-only: the senses tests and
/// benchmarks use it without linking the tools library.

#include <utility>

#include <Eigen/Geometry>

#include "faultline/perception/perception.h"
#include "faultline/sim/camera.h"

namespace faultline::testbed {

/// Moves `frame` into a perception frame. The camera pose goes over relative to the robot
/// base, X_RC = X_WR_true^-1 * X_WC, as the robot's kinematics would give it; perception
/// then places the cloud through whatever base pose the robot believes.
inline perception::RgbdFrame ToPerceptionFrame(sim::CameraFrame frame,
                                               const Eigen::Isometry3d& X_WR_true,
                                               double time_s = 0.0) {
  perception::RgbdFrame out;
  out.width = frame.width;
  out.height = frame.height;
  out.rgb8 = std::move(frame.rgb8);
  out.depth_m = std::move(frame.depth_m);
  out.intrinsics = {frame.intrinsics.fx, frame.intrinsics.fy, frame.intrinsics.cx,
                    frame.intrinsics.cy};
  out.X_RC = X_WR_true.inverse() * frame.X_WC;
  out.time_s = time_s;
  return out;
}

}  // namespace faultline::testbed
