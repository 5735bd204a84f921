#pragma once
/// @file
/// Log-space arithmetic used by every inference routine in faultline::isolation.

#include <cmath>
#include <limits>

namespace faultline::isolation {

/// log(0): the log-probability of an impossible event.
inline constexpr double kLogZero = -std::numeric_limits<double>::infinity();

/// log(exp(a) + exp(b)) without overflow or underflow; exact for a or b = kLogZero.
inline double LogAdd(double a, double b) noexcept {
  if (a < b) {
    const double t = a;
    a = b;
    b = t;
  }
  if (b == kLogZero) return a;
  return a + std::log1p(std::exp(b - a));
}

/// Natural log with log(0) = kLogZero (std::log already does this; named for intent).
inline double SafeLog(double p) noexcept { return p > 0.0 ? std::log(p) : kLogZero; }

}  // namespace faultline::isolation
