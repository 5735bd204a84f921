#include "faultline/sim/random.h"

#include <cmath>
#include <numbers>

namespace faultline::sim {

RandomStream::RandomStream(std::uint64_t seed, StreamId stream)
    : engine_(SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(stream))) {}

double RandomStream::Uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double RandomStream::Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

double RandomStream::Gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 1 - U lies in (0, 1], so the logarithm is finite.
  const double r = std::sqrt(-2.0 * std::log(1.0 - Uniform()));
  const double phi = 2.0 * std::numbers::pi * Uniform();
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

}  // namespace faultline::sim
