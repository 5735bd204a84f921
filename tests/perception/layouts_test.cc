// Fault-free detection rates over random layouts of the bundled objects, with the camera's
// realistic depth noise on: the acceptance numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "faultline/perception/perception.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/testbed/reference_scenes.h"
#include "faultline/testbed/senses.h"

namespace faultline::perception {
namespace {

// Visible: the object's centre projects into the image with a margin of 30 px (half the
// largest object's image size at 1.5 m), in front of the camera. Layouts keep 12 cm between
// centres, so from 45 deg down no object hides another.
bool Visible(const sim::CameraFrame& frame, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = frame.X_WC.inverse() * p_W;
  if (p_C.z() <= 0.0) return false;
  const double u = frame.intrinsics.fx * p_C.x() / p_C.z() + frame.intrinsics.cx;
  const double v = frame.intrinsics.fy * p_C.y() / p_C.z() + frame.intrinsics.cy;
  return u >= 30 && u < frame.width - 30 && v >= 30 && v < frame.height - 30;
}

TEST(PerceptionLayouts, FaultFreeDetectionOver100RandomLayouts) {
  sim::Camera camera(testbed::CameraParamsVga());
  const Perception perception(testbed::BundledObjectModels(&camera));
  PerceptionWorkspace workspace;
  const sim::DepthNoiseParams noise;
  std::mt19937_64 rng(20261212);
  const int num_objects = static_cast<int>(testbed::BundledObjects().size());
  // With noise on a percept is "at" its object when within 3 cm: sigma_z at 1.5 m is
  // 4.8 mm and the top band averages dozens of points, so 3 cm is the misidentification
  // scale (objects are >= 12 cm apart), not a precision claim.
  constexpr double kSameObject_m = 0.03;
  int visible = 0, named = 0, absent = 0, phantom = 0, reports = 0, wrong_reports = 0;
  int predicates = 0, predicates_ok = 0, segments = 0;
  int boxes_seen = 0, yaw_fits = 0;
  double yaw_error_sum = 0.0, yaw_error_max = 0.0;
  for (int layout_index = 0; layout_index < 100; ++layout_index) {
    const std::vector<testbed::Placement> layout = testbed::RandomLayout(&rng);
    sim::CameraFrame frame = camera.Render(testbed::MakeScene(layout), testbed::X_RC());
    sim::ApplyDepthNoise(noise, 1000 + layout_index, &frame);
    const isolation::Observation obs = perception.Perceive(
        testbed::ToPerceptionFrame(frame, Eigen::Isometry3d::Identity()),
        Eigen::Isometry3d::Identity(), {}, layout_index, &workspace);
    segments += static_cast<int>(obs.segments.size());
    for (int o = 0; o < num_objects; ++o) {
      const testbed::Placement* truth = nullptr;
      for (const auto& p : layout) {
        if (p.object == o) truth = &p;
      }
      const isolation::ObjectPercept* seen = nullptr;
      for (const auto& percept : obs.objects) {
        if (percept.object == o) seen = &percept;
      }
      const bool is_visible = truth != nullptr && Visible(frame, truth->Centre());
      const bool seen_at_truth =
          seen != nullptr && truth != nullptr && (seen->p_W - truth->Centre()).norm() < kSameObject_m;
      if (is_visible) {
        ++visible;
        named += seen_at_truth ? 1 : 0;
      }
      if (seen_at_truth && perception.models()[o].shape == ObjectShape::kBox) {
        ++boxes_seen;
        if (seen->yaw_rad) {
          const double error = std::abs(std::remainder(*seen->yaw_rad - truth->yaw_rad, std::numbers::pi / 2.0));
          ++yaw_fits;
          yaw_error_sum += error;
          yaw_error_max = std::max(yaw_error_max, error);
        }
      }
      if (truth == nullptr) {
        ++absent;
        phantom += seen != nullptr ? 1 : 0;
      }
      if (seen != nullptr) {
        ++reports;
        wrong_reports += seen_at_truth ? 0 : 1;
      }
      // Predicates of o against truth: object(o) iff visible, and for a seen object clear
      // and onground (every layout object stands alone on the ground).
      if (truth == nullptr || is_visible) {
        ++predicates;
        const bool object_ok = (seen != nullptr) == is_visible && (seen == nullptr || seen_at_truth);
        const bool relations_ok = seen == nullptr || (seen->clear && seen->onground);
        predicates_ok += object_ok && relations_ok ? 1 : 0;
      }
    }
  }
  const double named_rate = static_cast<double>(named) / visible;
  const double phantom_rate = static_cast<double>(phantom) / absent;
  const double wrong_rate = static_cast<double>(wrong_reports) / reports;
  const double predicate_rate = static_cast<double>(predicates_ok) / predicates;
  std::cout << "visible objects " << visible << ", named correctly " << named << " ("
            << 100.0 * named_rate << "%)\n"
            << "absent objects " << absent << ", reported anyway " << phantom << " ("
            << 100.0 * phantom_rate << "%)\n"
            << "object reports " << reports << ", not at a true object " << wrong_reports << " ("
            << 100.0 * wrong_rate << "%)\n"
            << "object predicates " << predicates << ", matching truth " << predicates_ok << " ("
            << 100.0 * predicate_rate << "%)\n"
            << "spurious segments " << segments << "\n"
            << "boxes seen " << boxes_seen << ", yaw fitted " << yaw_fits << ", error mean "
            << yaw_error_sum / std::max(yaw_fits, 1) * 180.0 / std::numbers::pi << " deg, max "
            << yaw_error_max * 180.0 / std::numbers::pi << " deg\n";
  EXPECT_GE(named_rate, 0.99);
  EXPECT_LE(phantom_rate, 0.01);
  EXPECT_LE(wrong_rate, 0.01);
  EXPECT_GE(predicate_rate, 0.99);
  // A segment is an unmatched cluster; in these layouts every cluster is a known object.
  EXPECT_LE(segments, 1);
  // A box's yaw, one frame with the default depth noise (measured: 80% fitted, mean error
  // 2.6 deg, max 10 deg; noise-free 100%, 0.3 deg, 4.6 deg). The tracker averages the fits
  // of successive frames; the grasp needs well under the task's 10 deg jitter.
  EXPECT_GE(yaw_fits, 0.7 * boxes_seen);
  EXPECT_LE(yaw_error_sum / std::max(yaw_fits, 1), 4.0 * std::numbers::pi / 180.0);
  EXPECT_LE(yaw_error_max, 15.0 * std::numbers::pi / 180.0);
}

}  // namespace
}  // namespace faultline::perception
