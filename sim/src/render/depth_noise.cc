#include "faultline/sim/depth_noise.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

namespace faultline::sim {

namespace {

// Random draws defined by std::mt19937_64's output alone (std::uniform_real_distribution,
// generate_canonical and std::normal_distribution differ across standard libraries).
// Each 64-bit output is split into two 32-bit uniforms: 2^-32 resolution is far below
// anything the noise model resolves, and it halves the generator's cost per pixel.
class NoiseStream {
 public:
  explicit NoiseStream(std::uint64_t seed) : rng_(seed) {}

  /// Uniform in [0, 1).
  double Uniform() {
    if (has_half_) {
      has_half_ = false;
      return static_cast<double>(half_) * 0x1.0p-32;
    }
    const std::uint64_t bits = rng_();
    half_ = static_cast<std::uint32_t>(bits);
    has_half_ = true;
    return static_cast<double>(bits >> 32) * 0x1.0p-32;
  }

  /// Standard normal by Marsaglia's polar form of Box-Muller: a uniform point in the unit
  /// disc gives two independent normals with one log and one sqrt and no trigonometry; the
  /// second is kept for the next call.
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double x, y, r2;
    do {
      x = 2.0 * Uniform() - 1.0;
      y = 2.0 * Uniform() - 1.0;
      r2 = x * x + y * y;
    } while (r2 >= 1.0 || r2 == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(r2) / r2);
    spare_ = y * scale;
    has_spare_ = true;
    return x * scale;
  }

 private:
  std::mt19937_64 rng_;
  std::uint32_t half_ = 0;
  bool has_half_ = false;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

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

void ApplyDepthNoise(const DepthNoiseParams& params, std::uint64_t seed, CameraFrame* frame) {
  ValidateDepthNoiseParams(params);
  const int w = frame->width;
  const int h = frame->height;
  if (w <= 0 || h <= 0 ||
      frame->depth_m.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw std::invalid_argument("depth noise: frame is " + std::to_string(w) + "x" +
                                std::to_string(h) + " but holds " +
                                std::to_string(frame->depth_m.size()) + " depth values");
  }
  NoiseStream rng(seed);
  // Edges are judged on the clean image. The copy lives in a per-thread buffer: a fresh
  // megabyte allocation per frame would come from mmap and fault in every page.
  thread_local std::vector<float> ideal;
  ideal = frame->depth_m;
  const double fb = frame->intrinsics.fx * params.baseline_m;  // disparity = fb / z [px]
  auto at = [&](int r, int c) { return ideal[static_cast<std::size_t>(r) * w + c]; };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const double z = at(r, c);
      float& out = frame->depth_m[static_cast<std::size_t>(r) * w + c];
      if (z <= 0.0) continue;  // no return stays no return; draws nothing
      // A neighbour with no return counts as an edge: it is a silhouette against the void.
      bool edge = false;
      const int dr[4] = {-1, 1, 0, 0};
      const int dc[4] = {0, 0, -1, 1};
      for (int i = 0; i < 4 && !edge; ++i) {
        const int rr = r + dr[i];
        const int cc = c + dc[i];
        if (rr < 0 || rr >= h || cc < 0 || cc >= w) continue;
        const double zn = at(rr, cc);
        edge = zn <= 0.0 || std::abs(zn - z) > params.edge_jump_m;
      }
      if (rng.Uniform() < (edge ? params.edge_dropout_prob : params.dropout_prob)) {
        out = 0.f;
        continue;
      }
      const double noise = rng.Normal();
      const double sigma = params.sigma_0_m + params.sigma_quad_per_m * z * z;
      const double noisy = z + sigma * noise;
      // Quantise the disparity the sensor would measure; guard against a draw that lands at
      // or behind the camera (only possible with absurd sigmas).
      const double disparity = fb / std::max(noisy, 1e-3);
      // Round half up by truncation: the ratio is positive, and this stays inline.
      const auto nearest = static_cast<std::int64_t>(disparity / params.disparity_step_px + 0.5);
      const double steps = std::max(1.0, static_cast<double>(nearest));
      out = static_cast<float>(fb / (steps * params.disparity_step_px));
    }
  }
}

}  // namespace faultline::sim
