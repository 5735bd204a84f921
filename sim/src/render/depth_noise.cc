#include "faultline/sim/depth_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "faultline/sim/random.h"

namespace faultline::sim {

namespace {

// Every pixel draws from its own counter-based stream: 64 bits = SplitMix64 of the tick's
// key advanced by the pixel index (the SplitMix64 generator's output at that position), so
// a pixel's noise does not depend on how many draws the pixels before it took, and the
// image is defined by the seed alone on every platform. The top 24 bits give the dropout
// uniform (resolution 6e-8, far below any dropout probability used), the low 16 bits pick
// the Gaussian draw from an inverse-CDF table.
constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

// Pixel p's bits are SplitMix64(key + p * kGoldenGamma) (unsigned arithmetic wraps, so
// the row's part of the product may be taken out: key + r w G + c G).

// Disparity step counts below this read their depth from a table: at VGA (fb_step about
// 250) that covers every depth beyond 6 cm, so in practice every pixel.
constexpr int kStepTableSize = 4096;

// Standard normal quantiles at the midpoints of 2^16 equal-probability cells: a draw is one
// table read. The discrete distribution has the normal's symmetry, variance 1 - 2.0e-5 and
// its largest value at 4.32 sigma (the continuous normal puts 1.5e-5 beyond that), all below
// what the depth model resolves after disparity quantisation.
constexpr int kNormalTableBits = 16;

double InverseNormalCdf(double p) {
  // Acklam's rational approximation (relative error 1.2e-9), refined by one Halley step on
  // Phi(x) = erfc(-x / sqrt 2) / 2 to full double precision.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x;
  if (p < kLow || p > 1.0 - kLow) {
    const double q = std::sqrt(-2.0 * std::log(p < kLow ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - kLow) x = -x;
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

const std::vector<float>& NormalTable() {
  static const std::vector<float> table = [] {
    constexpr int n = 1 << kNormalTableBits;
    std::vector<float> t(n);
    for (int k = 0; k < n / 2; ++k) {
      // Fill the lower half and mirror it: the table is exactly antisymmetric.
      const auto z = static_cast<float>(InverseNormalCdf((k + 0.5) / n));
      t[static_cast<std::size_t>(k)] = z;
      t[static_cast<std::size_t>(n - 1 - k)] = -z;
    }
    return t;
  }();
  return table;
}

void Require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("depth noise: ") + field + " must be " + rule +
                                ", got " + std::to_string(value));
  }
}

}  // namespace

void ValidateDepthNoiseParams(const DepthNoiseParams& p) {
  Require(p.sigma_0_m >= 0.0 && std::isfinite(p.sigma_0_m), "sigma_0_m", p.sigma_0_m, ">= 0");
  Require(p.sigma_quad_per_m >= 0.0 && std::isfinite(p.sigma_quad_per_m), "sigma_quad_per_m",
          p.sigma_quad_per_m, ">= 0");
  Require(p.baseline_m > 0.0 && std::isfinite(p.baseline_m), "baseline_m", p.baseline_m, "> 0");
  Require(p.disparity_step_px > 0.0 && std::isfinite(p.disparity_step_px), "disparity_step_px",
          p.disparity_step_px, "> 0");
  Require(p.edge_jump_m >= 0.0, "edge_jump_m", p.edge_jump_m, ">= 0");
  Require(p.edge_dropout_prob >= 0.0 && p.edge_dropout_prob <= 1.0, "edge_dropout_prob",
          p.edge_dropout_prob, "in [0, 1]");
  Require(p.dropout_prob >= 0.0 && p.dropout_prob <= 1.0, "dropout_prob", p.dropout_prob,
          "in [0, 1]");
}

void ApplyDepthNoise(const DepthNoiseParams& params, std::uint64_t seed, CameraFrame* frame,
                     DepthNoiseWorkspace* workspace, int grid_stride) {
  ValidateDepthNoiseParams(params);
  if (grid_stride < 1) {
    throw std::invalid_argument("depth noise: grid_stride must be >= 1, got " + std::to_string(grid_stride));
  }
  const int w = frame->width;
  const int h = frame->height;
  if (w <= 0 || h <= 0 ||
      frame->depth_m.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw std::invalid_argument("depth noise: frame is " + std::to_string(w) + "x" +
                                std::to_string(h) + " but holds " +
                                std::to_string(frame->depth_m.size()) + " depth values");
  }
  const std::uint64_t key = SplitMix64(seed);
  const float* normal = NormalTable().data();
  const double dropout_threshold = params.dropout_prob * 0x1.0p24;
  const double edge_dropout_threshold = params.edge_dropout_prob * 0x1.0p24;
  // Edges are judged on the clean image. On the whole image that is a copy in the workspace
  // (which keeps its capacity from frame to frame); on a grid of stride >= 2 the frame itself
  // is clean where they are judged, since a grid pixel's 4-neighbours are all off the grid
  // and stay untouched until every grid pixel is done.
  const float* ideal = frame->depth_m.data();
  if (grid_stride == 1) {
    workspace->ideal_depth_m = frame->depth_m;
    ideal = workspace->ideal_depth_m.data();
  }
  // Disparity in quantisation steps: k = fb / (z * step); depth comes back as fb / (k step).
  const double fb_step = frame->intrinsics.fx * params.baseline_m / params.disparity_step_px;
  // The depth of k steps, float(fb_step / k), read from a table for k below its size (the
  // same division, done once per k instead of once per pixel: bit for bit the same depth).
  std::vector<float>& depth_of_steps = workspace->depth_of_steps;
  if (workspace->step_depth_key != fb_step || depth_of_steps.empty()) {
    depth_of_steps.resize(kStepTableSize);
    depth_of_steps[0] = 0.f;  // never read: k >= 1
    for (int k = 1; k < kStepTableSize; ++k) depth_of_steps[static_cast<std::size_t>(k)] = static_cast<float>(fb_step / k);
    workspace->step_depth_key = fb_step;
  }
  const float* step_depth = depth_of_steps.data();
  const auto edge_jump = static_cast<float>(params.edge_jump_m);
  // A neighbour with no return counts as an edge: it is a silhouette against the void.
  auto jumps = [edge_jump](float z, float zn) { return zn <= 0.f || std::abs(zn - z) > edge_jump; };
  for (int r = 0; r < h; r += grid_stride) {
    const float* row = ideal + static_cast<std::size_t>(r) * w;
    const float* up = r > 0 ? row - w : nullptr;
    const float* down = r + 1 < h ? row + w : nullptr;
    float* out = frame->depth_m.data() + static_cast<std::size_t>(r) * w;
    const std::uint64_t row_key = key + static_cast<std::uint64_t>(r) * static_cast<std::uint64_t>(w) * kGoldenGamma;
    for (int c = 0; c < w; c += grid_stride) {
      const float z = row[c];
      if (z <= 0.f) continue;  // no return stays no return; draws nothing
      const bool edge = (up != nullptr && jumps(z, up[c])) || (down != nullptr && jumps(z, down[c])) ||
                        (c > 0 && jumps(z, row[c - 1])) || (c + 1 < w && jumps(z, row[c + 1]));
      // Pixel r * w + c's bits, the row's part of the product hoisted.
      const std::uint64_t bits = SplitMix64(row_key + static_cast<std::uint64_t>(c) * kGoldenGamma);
      if (static_cast<double>(bits >> 40) < (edge ? edge_dropout_threshold : dropout_threshold)) {
        out[c] = 0.f;
        continue;
      }
      const double sigma = params.sigma_0_m + params.sigma_quad_per_m * z * z;
      const double noisy = z + sigma * normal[bits & ((1u << kNormalTableBits) - 1)];
      // Quantise the disparity the sensor would measure (round half up by truncation: the
      // ratio is positive); guard against a draw that lands at or behind the camera (only
      // possible with absurd sigmas).
      const double steps = std::max(1.0, std::floor(fb_step / std::max(noisy, 1e-3) + 0.5));
      out[c] = steps < kStepTableSize ? step_depth[static_cast<int>(steps)] : static_cast<float>(fb_step / steps);
    }
  }
  if (grid_stride == 1) return;
  // The pixels off the grid were never measured.
  for (int r = 0; r < h; ++r) {
    float* out = frame->depth_m.data() + static_cast<std::size_t>(r) * w;
    if (r % grid_stride != 0) {
      std::fill(out, out + w, 0.f);
      continue;
    }
    for (int c = 0; c < w; c += grid_stride) std::fill(out + c + 1, out + std::min(c + grid_stride, w), 0.f);
  }
}

void ApplyDepthNoise(const DepthNoiseParams& params, std::uint64_t seed, CameraFrame* frame) {
  DepthNoiseWorkspace workspace;
  ApplyDepthNoise(params, seed, frame, &workspace);
}

}  // namespace faultline::sim
