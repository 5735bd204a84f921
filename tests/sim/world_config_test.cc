// The scenario's plain configuration: planar poses and parameter validation.
#include "faultline/sim/world_config.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace faultline::sim {
namespace {

// Hand-computed: yaw 30 deg has cos = sqrt(3)/2, sin = 1/2, so the base's +x axis points
// along (sqrt(3)/2, 1/2, 0) of W and its +y along (-1/2, sqrt(3)/2, 0). Tolerance: sin,
// cos and each product and sum are within an ulp of the exact value, a few ulps of 1.
TEST(ToIsometry, RotatesAboutZByTheYawAndTranslatesToTheHeight) {
  const Eigen::Isometry3d X = ToIsometry(Pose2{1.0, -2.0, std::numbers::pi / 6.0}, 0.3);
  constexpr double kTol = 4.0 * std::numeric_limits<double>::epsilon();
  const double c = std::sqrt(3.0) / 2.0;
  Eigen::Matrix3d R;
  R << c, -0.5, 0.0,  //
      0.5, c, 0.0,    //
      0.0, 0.0, 1.0;
  EXPECT_TRUE(X.linear().isApprox(R, kTol)) << X.linear();
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(1.0, -2.0, 0.3), kTol)) << X.translation();
  // A point 1 m ahead of the base and 2 m to its left.
  const Eigen::Vector3d p_W = X * Eigen::Vector3d(1.0, 2.0, 0.0);
  EXPECT_NEAR(p_W.x(), 1.0 + c - 1.0, kTol);
  EXPECT_NEAR(p_W.y(), -2.0 + 0.5 + 2.0 * c, kTol);
  EXPECT_NEAR(p_W.z(), 0.3, kTol);
}

TEST(ToIsometry, DefaultsToTheGroundPlane) {
  const Eigen::Isometry3d X = ToIsometry(Pose2{0.5, 0.25, 0.0});
  EXPECT_TRUE(X.linear().isIdentity());
  EXPECT_EQ(X.translation(), Eigen::Vector3d(0.5, 0.25, 0.0));
}

}  // namespace
}  // namespace faultline::sim
