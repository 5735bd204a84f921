// The structured-light depth noise model against its defining statistics.
#include "faultline/sim/depth_noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace faultline::sim {
namespace {

// A fronto-parallel wall at z_m over the whole image (left half) and, optionally, a nearer
// wall over the right half so the middle column is a depth edge.
CameraFrame Walls(double left_z_m, double right_z_m, int width = 320, int height = 240) {
  CameraFrame frame;
  frame.width = width;
  frame.height = height;
  frame.intrinsics = {433.0, 433.0, 0.5 * (width - 1), 0.5 * (height - 1)};
  frame.depth_m.resize(static_cast<std::size_t>(width) * height);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      frame.depth_m[static_cast<std::size_t>(r) * width + c] =
          static_cast<float>(c < width / 2 ? left_z_m : right_z_m);
    }
  }
  return frame;
}

TEST(DepthNoise, SameSeedSameImageOtherSeedOtherImage) {
  const DepthNoiseParams params;
  CameraFrame a = Walls(1.5, 1.5), b = a, c = a;
  ApplyDepthNoise(params, 42, &a);
  ApplyDepthNoise(params, 42, &b);
  ApplyDepthNoise(params, 43, &c);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_NE(a.depth_m, c.depth_m);
}

// The workspace is scratch only: one reused across frames of other sizes and contents gives
// each frame exactly what a fresh workspace gives.
TEST(DepthNoise, ReusedWorkspaceCarriesNothingBetweenFrames) {
  const DepthNoiseParams params;
  DepthNoiseWorkspace workspace;
  for (const CameraFrame& clean : {Walls(0.9, 0.6, 64, 48), Walls(1.5, 1.5), Walls(2.0, 1.2, 32, 24)}) {
    CameraFrame reused = clean, fresh = clean;
    ApplyDepthNoise(params, 5, &reused, &workspace);
    ApplyDepthNoise(params, 5, &fresh);
    EXPECT_EQ(reused.depth_m, fresh.depth_m) << clean.width << "x" << clean.height;
  }
}

// Noising only a grid (the pixels perception reads) gives each grid pixel exactly its value
// in the whole image, edges and holes included, and takes every return off the grid. Odd
// sizes put the grid against the last row and column; the hole and the step make edges on
// and off the grid.
TEST(DepthNoise, GridStrideMeasuresTheGridAsTheWholeImageDoes) {
  const DepthNoiseParams params;
  CameraFrame clean = Walls(0.9, 0.6, 65, 49);
  for (int r = 10; r < 17; ++r) {
    for (int c = 5; c < 14; ++c) clean.depth_m[static_cast<std::size_t>(r) * clean.width + c] = 0.f;
  }
  CameraFrame whole = clean;
  ApplyDepthNoise(params, 9, &whole);
  for (const int stride : {2, 3, 4}) {
    CameraFrame grid = clean;
    DepthNoiseWorkspace workspace;
    ApplyDepthNoise(params, 9, &grid, &workspace, stride);
    int on_grid_returns = 0;
    for (int r = 0; r < clean.height; ++r) {
      for (int c = 0; c < clean.width; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * clean.width + c;
        if (r % stride == 0 && c % stride == 0) {
          EXPECT_EQ(grid.depth_m[i], whole.depth_m[i]) << "stride " << stride << " pixel " << c << "," << r;
          on_grid_returns += grid.depth_m[i] > 0.f;
        } else {
          EXPECT_EQ(grid.depth_m[i], 0.f) << "stride " << stride << " pixel " << c << "," << r;
        }
      }
    }
    EXPECT_GT(on_grid_returns, 0) << "stride " << stride;
  }
  CameraFrame frame = clean;
  DepthNoiseWorkspace workspace;
  EXPECT_THROW(ApplyDepthNoise(params, 9, &frame, &workspace, 0), std::invalid_argument);
}

// Without quantisation (a vanishing disparity step) and dropouts, the spread about the true
// depth is sigma_0 + k z^2. Over N = 76800 draws the sample standard deviation has relative
// standard error 1/sqrt(2N) = 0.26%; 2% is about 8 standard errors.
TEST(DepthNoise, AxialNoiseGrowsWithTheSquareOfDistance) {
  DepthNoiseParams params;
  params.disparity_step_px = 1e-9;
  params.dropout_prob = 0.0;
  for (const double z : {0.8, 1.6, 3.2}) {
    CameraFrame frame = Walls(z, z);
    ApplyDepthNoise(params, 7, &frame);
    double sum = 0.0, sum_sq = 0.0;
    for (const float d : frame.depth_m) sum += d - z, sum_sq += (d - z) * (d - z);
    const double n = static_cast<double>(frame.depth_m.size());
    const double std_dev = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
    const double sigma = params.sigma_0_m + params.sigma_quad_per_m * z * z;
    EXPECT_NEAR(std_dev, sigma, 0.02 * sigma) << "z = " << z;
    EXPECT_NEAR(sum / n, 0.0, 5.0 * sigma / std::sqrt(n)) << "z = " << z;
  }
}

// The draws are normal in shape, not only in spread: the fractions beyond 1, 2 and 3 sigma
// over N = 307200 pixels match 2 (1 - Phi(k)) within 5 binomial standard errors
// sqrt(p (1 - p) / N) (the inverse-CDF table's largest draw, 4.32 sigma, cuts off 1.5e-5).
TEST(DepthNoise, DrawsHaveGaussianTails) {
  DepthNoiseParams params;
  params.disparity_step_px = 1e-9;
  params.dropout_prob = 0.0;
  const double z = 1.0;
  CameraFrame frame = Walls(z, z, 640, 480);
  ApplyDepthNoise(params, 11, &frame);
  const double sigma = params.sigma_0_m + params.sigma_quad_per_m * z * z;
  const double n = static_cast<double>(frame.depth_m.size());
  for (const double k : {1.0, 2.0, 3.0}) {
    double beyond = 0.0;
    for (const float d : frame.depth_m) beyond += std::abs(d - z) > k * sigma ? 1.0 : 0.0;
    const double p = std::erfc(k / std::sqrt(2.0));
    EXPECT_NEAR(beyond / n, p, 5.0 * std::sqrt(p * (1.0 - p) / n)) << k << " sigma";
  }
}

// Every returned depth sits on the disparity grid z = fx b / (k step), k integer.
TEST(DepthNoise, DepthIsQuantisedInDisparity) {
  const DepthNoiseParams params;
  CameraFrame frame = Walls(2.0, 1.0);
  ApplyDepthNoise(params, 3, &frame);
  const double fb = frame.intrinsics.fx * params.baseline_m;
  int returns = 0;
  for (const float d : frame.depth_m) {
    if (d == 0.f) continue;
    const double k = fb / (d * params.disparity_step_px);
    // float storage: relative error 2^-24 in d, so k is off by at most k * 2^-24 (< 1e-3).
    ASSERT_NEAR(k, std::round(k), 1e-3);
    ++returns;
  }
  EXPECT_GT(returns, 0);
}

// Dropout rates: the two columns either side of the 1 m jump are edge pixels and drop with
// edge_dropout_prob; the rest with dropout_prob. Binomial standard errors: 480 edge pixels
// at p = 0.5 give 2.3%, so 10% is > 4 sigma; 76320 others at 0.001 give 0.011%, so a 0.1%
// band is ~ 9 sigma.
TEST(DepthNoise, DropoutsConcentrateAtDepthEdges) {
  const DepthNoiseParams params;
  CameraFrame frame = Walls(2.0, 1.0);
  ApplyDepthNoise(params, 11, &frame);
  int edge = 0, edge_dropped = 0, other = 0, other_dropped = 0;
  for (int r = 0; r < frame.height; ++r) {
    for (int c = 0; c < frame.width; ++c) {
      const bool at_edge = c == frame.width / 2 - 1 || c == frame.width / 2;
      const bool dropped = frame.depth_m[static_cast<std::size_t>(r) * frame.width + c] == 0.f;
      (at_edge ? edge : other) += 1;
      (at_edge ? edge_dropped : other_dropped) += dropped ? 1 : 0;
    }
  }
  EXPECT_NEAR(static_cast<double>(edge_dropped) / edge, params.edge_dropout_prob, 0.1);
  EXPECT_NEAR(static_cast<double>(other_dropped) / other, params.dropout_prob, 0.001);
}

TEST(DepthNoise, NoReturnStaysNoReturn) {
  CameraFrame frame = Walls(0.0, 1.0);
  ApplyDepthNoise(DepthNoiseParams{}, 5, &frame);
  for (int r = 0; r < frame.height; ++r) {
    for (int c = 0; c < frame.width / 2; ++c) {
      ASSERT_EQ(frame.depth_m[static_cast<std::size_t>(r) * frame.width + c], 0.f);
    }
  }
}

TEST(DepthNoise, RejectsBadParamsAndMismatchedFrame) {
  CameraFrame frame = Walls(1.0, 1.0);
  DepthNoiseParams params;
  params.edge_dropout_prob = 1.5;
  EXPECT_THROW(ApplyDepthNoise(params, 1, &frame), std::invalid_argument);
  params = DepthNoiseParams{};
  params.baseline_m = 0.0;
  EXPECT_THROW(ApplyDepthNoise(params, 1, &frame), std::invalid_argument);
  frame.depth_m.pop_back();
  EXPECT_THROW(ApplyDepthNoise(DepthNoiseParams{}, 1, &frame), std::invalid_argument);
}

}  // namespace
}  // namespace faultline::sim
