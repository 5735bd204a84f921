#pragma once
/// @file
/// Seeded random streams. Every random draw of an episode comes from a stream
/// derived from the scenario seed and a fixed stream id:
///   stream seed = SplitMix64(SplitMix64(seed) ^ stream_id)
/// feeding std::mt19937_64 (whose output sequence the C++ standard fixes).
/// Uniform and Gaussian variates are computed here from the raw 64-bit outputs
/// (53-bit mantissa, Box-Muller) instead of std::*_distribution, whose outputs
/// differ between standard libraries.

#include <cstdint>
#include <random>

namespace faultline::sim {

/// Stream ids; new streams get new ids so existing ones keep their sequences.
enum class StreamId : std::uint64_t {
  kPoseJitter = 1,
  kPressureNoise = 2,
  kFaultFlicker = 3,
};

/// The SplitMix64 finaliser (Steele, Lea and Flood 2014): a bijective mix of 64 bits.
/// Inline: the depth noise calls it once per pixel.
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, StreamId stream);

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  /// Standard normal (Box-Muller; the second variate of each pair is kept).
  double Gaussian();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace faultline::sim
